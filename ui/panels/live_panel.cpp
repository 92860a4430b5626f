#include "panels/live_panel.h"

#include <utility>

#include <QDockWidget>
#include <QFormLayout>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QSpinBox>
#include <QToolButton>

#include "actions/editor_actions.h"
#include "flows/live_source_flow.h"

namespace studio {

LivePanel::LivePanel(LiveSourceFlow* live, const EditorActions& a, QWidget* parent)
    : QWidget(parent),
      live_(live),
      source_(new QLabel(this)),
      state_(new QLabel(this)),
      counts_(new QLabel(this)),
      memory_(new QLabel(this)),
      keepFolder_(new QLabel(this)),
      history_(new QSpinBox(this)) {
  setObjectName("livePanel");
  for (QLabel* label : {source_, state_, counts_, memory_, keepFolder_})
    label->setTextInteractionFlags(Qt::TextSelectableByMouse);
  // Long texts wrap rather than widen the dock; the source (a path or URL, its size
  // and rate) and the keep folder are shortened in the middle to one line each, whole
  // in their tooltips.
  for (QLabel* label : {state_, counts_, memory_})
    label->setWordWrap(true);
  for (QLabel* label : {source_, keepFolder_})
    label->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  state_->setObjectName("liveState");
  counts_->setToolTip(tr("Frames the display had no time for are not shown: the newest wins"));
  history_->setObjectName("historyFrames");
  history_->setRange(0, 10000);
  history_->setSuffix(tr(" frames"));
  history_->setValue(live_->historyFrames());
  history_->setToolTip(tr("How many of the last frames are kept to step through while frozen"));
  connect(history_, qOverload<int>(&QSpinBox::valueChanged), live_,
          &LiveSourceFlow::setHistoryFrames);

  // Wide and low, under the image: the source's buttons on the left, what it does in
  // the middle, what it keeps on the right; three rows high.
  auto* buttons = new QGridLayout;
  buttons->setSpacing(2);
  const QList<QList<QAction*>> rows = {{a.openSource, a.reconnectSource, a.stopSource, a.loopVideo},
                                       {a.freezeLive, a.stepBack, a.stepForward},
                                       {a.keepFrame, a.recordLive, a.chooseKeepFolder}};
  for (int r = 0; r < rows.size(); ++r)
    for (int c = 0; c < rows[r].size(); ++c) {
      auto* button = new QToolButton(this);
      button->setDefaultAction(rows[r][c]);
      button->setToolButtonStyle(Qt::ToolButtonTextOnly);
      button->setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Fixed);
      buttons->addWidget(button, r, c);
    }
  buttons->setRowStretch(rows.size(), 1);

  auto* playing = new QFormLayout;
  playing->setVerticalSpacing(2);
  playing->addRow(tr("Source:"), source_);
  playing->addRow(tr("State:"), state_);
  playing->addRow(tr("Frames:"), counts_);
  auto* keeping = new QFormLayout;
  keeping->setVerticalSpacing(2);
  keeping->addRow(tr("History:"), history_);
  keeping->addRow(QString(), memory_);
  keeping->addRow(tr("Keep in:"), keepFolder_);
  // As low as the frame strip's row, so that a source opening does not move the image.
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(6, 4, 6, 4);
  layout->addLayout(buttons, 0);
  layout->addSpacing(8);
  layout->addLayout(playing, 3);
  layout->addSpacing(8);
  layout->addLayout(keeping, 2);
  connect(live_, &LiveSourceFlow::stateChanged, this, &LivePanel::refresh);
  connect(live_, &LiveSourceFlow::stateChanged, this, &LivePanel::revealOnOpen);
  connect(live_, &LiveSourceFlow::statsChanged, this, &LivePanel::refresh);
  refresh();
}

void LivePanel::refresh() {
  using State = LiveSourceFlow::State;
  sourceText_ = live_->state() == State::Idle ? tr("none (File > Open Source, Ctrl+L)")
                                              : live_->description();
  keepText_ = live_->keepFolder().isEmpty() ? tr("not chosen yet (asked on the first Keep)")
                                            : live_->keepFolder();
  showElidedTexts();
  switch (live_->state()) {
    case State::Idle:
      state_->setText(tr("No source open"));
      break;
    case State::Opening:
      state_->setText(tr("Opening..."));
      break;
    case State::Playing:
      state_->setText(
          live_->frozen()
              ? tr("Frozen at frame %1 (%2 of the last %3)")
                    .arg(live_->shownFrame() ? qlonglong(live_->shownFrame()->sequence) : 0)
                    .arg(live_->historyPosition() + 1)
                    .arg(live_->historyLength())
          : live_->recording() ? tr("Playing, recording")
                               : tr("Playing"));
      break;
    case State::Stopped:
      state_->setText(live_->stoppedWhy());
      break;
  }
  counts_->setText(tr("%1 captured, %2 not shown").arg(live_->captured()).arg(live_->dropped()));
  memory_->setText(tr("%1 held, %2 MiB")
                       .arg(live_->historySize())
                       .arg(live_->historyBytes() / double(1 << 20), 0, 'f', 1));
}

void LivePanel::revealOnOpen() {
  const auto state = live_->state();
  const bool opened = state == LiveSourceFlow::State::Opening ||
                      (state == LiveSourceFlow::State::Playing && live_->watchingFolder());
  if (!opened) return;
  // The dock is shown with the source, then the user's to close.
  QDockWidget* dock = nullptr;
  for (QWidget* w = parentWidget(); w && !dock; w = w->parentWidget())
    dock = qobject_cast<QDockWidget*>(w);
  if (!dock) return;
  dock->setVisible(true);
  dock->raise();
}

void LivePanel::showElidedTexts() {
  for (auto [label, text] : {std::pair{source_, sourceText_}, std::pair{keepFolder_, keepText_}}) {
    label->setText(label->fontMetrics().elidedText(text, Qt::ElideMiddle, label->width()));
    label->setToolTip(text);
  }
}

void LivePanel::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  showElidedTexts();  // after the layout has given the labels their new widths
}

}  // namespace studio
