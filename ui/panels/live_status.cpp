#include "panels/live_status.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QToolButton>

#include "ctab/live/source_spec.h"
#include "flows/live_source_flow.h"

namespace studio {

LiveStatus::LiveStatus(LiveSourceFlow* live, QAction* reconnect, QWidget* parent)
    : QWidget(parent),
      live_(live),
      rates_(new QLabel(this)),
      lossy_(new QLabel(tr(" lossy source "), this)),
      reconnect_(new QToolButton(this)) {
  setObjectName("liveStatus");
  rates_->setObjectName("liveRates");
  lossy_->setObjectName("lossyWarning");
  lossy_->setStyleSheet("QLabel { background: #b9770e; color: white; border-radius: 3px; }");
  reconnect_->setDefaultAction(reconnect);
  reconnect_->setObjectName("reconnectButton");
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(rates_);
  layout->addWidget(lossy_);
  layout->addWidget(reconnect_);
  connect(live_, &LiveSourceFlow::stateChanged, this, &LiveStatus::refresh);
  connect(live_, &LiveSourceFlow::statsChanged, this, &LiveStatus::refresh);
  refresh();
}

void LiveStatus::refresh() {
  using State = LiveSourceFlow::State;
  const State state = live_->state();
  setVisible(state != State::Idle);
  reconnect_->setVisible(state == State::Stopped);
  if (const ctab::SourceInfo* info = live_->info(); info && info->lossy) {
    lossy_->setVisible(true);
    lossy_->setText(tr(" lossy: %1 ").arg(QString::fromStdString(ctab::codecName(info->codec))));
    lossy_->setToolTip(tr("The source is compressed (%1): its colours are not the robot's raw "
                          "colours, so check a table calibrated on it on raw frames")
                           .arg(QString::fromStdString(ctab::codecName(info->codec))));
  } else {
    lossy_->setVisible(false);
  }
  QString text;
  switch (state) {
    case State::Idle:
      break;
    case State::Opening:
      text = tr("Opening %1...").arg(live_->sourceText());
      break;
    case State::Playing:
      if (live_->watchingFolder())
        text = tr("Watching %1").arg(live_->sourceText());
      else if (live_->frozen())
        // The frame by its capture number, as Keep names it; its place in the history after.
        text = tr("Frozen: frame %1 (%2 of the last %3)")
                   .arg(live_->shownFrame() ? qlonglong(live_->shownFrame()->sequence) : 0)
                   .arg(live_->historyPosition() + 1)
                   .arg(live_->historyLength());
      else
        text = tr("Capture: %1 fps | Display: %2 fps")
                   .arg(live_->captureRate(), 0, 'f', 1)
                   .arg(live_->displayRate(), 0, 'f', 1);
      break;
    case State::Stopped:
      text = live_->failed() ? tr("Stopped") : tr("Ended");
      break;
  }
  if (live_->recording()) text += tr("  \u25cf REC");
  rates_->setText(text);
  rates_->setToolTip(state == State::Stopped ? live_->stoppedWhy() : live_->description());
}

}  // namespace studio
