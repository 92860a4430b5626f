#include "panels/live_panel.h"

#include <QDockWidget>
#include <QFormLayout>
#include <QGridLayout>
#include <QLabel>
#include <QMainWindow>
#include <QSpinBox>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>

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
  for (QLabel* label : {source_, state_, counts_, memory_, keepFolder_}) {
    label->setWordWrap(true);
    label->setTextInteractionFlags(Qt::TextSelectableByMouse);
  }
  state_->setObjectName("liveState");
  history_->setObjectName("historyFrames");
  history_->setRange(0, 10000);
  history_->setSuffix(tr(" frames"));
  history_->setValue(live_->historyFrames());
  history_->setToolTip(tr("How many of the last frames are kept to step through while frozen"));
  connect(history_, qOverload<int>(&QSpinBox::valueChanged), live_, &LiveSourceFlow::setHistoryFrames);

  // Three by three, so that the panel fits the right column without scrolling sideways.
  auto* buttons = new QGridLayout;
  const QList<QList<QAction*>> rows = {{a.openSource, a.reconnectSource, a.stopSource},
                                       {a.freezeLive, a.stepBack, a.stepForward},
                                       {a.keepFrame, a.recordLive, a.chooseKeepFolder}};
  for (int r = 0; r < rows.size(); ++r)
    for (int c = 0; c < rows[r].size(); ++c) {
      auto* button = new QToolButton(this);
      button->setDefaultAction(rows[r][c]);
      button->setToolButtonStyle(Qt::ToolButtonTextOnly);
      button->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
      buttons->addWidget(button, r, c);
    }
  auto* loop = new QToolButton(this);
  loop->setDefaultAction(a.loopVideo);

  auto* form = new QFormLayout;
  form->addRow(tr("Source:"), source_);
  form->addRow(tr("State:"), state_);
  form->addRow(tr("Frames:"), counts_);
  form->addRow(tr("History:"), history_);
  form->addRow(QString(), memory_);
  form->addRow(tr("Keep folder:"), keepFolder_);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(buttons);
  layout->addLayout(form);
  auto* extras = new QHBoxLayout;
  extras->addWidget(loop);
  extras->addStretch(1);
  layout->addLayout(extras);
  layout->addStretch(1);
  connect(live_, &LiveSourceFlow::stateChanged, this, &LivePanel::refresh);
  connect(live_, &LiveSourceFlow::stateChanged, this, &LivePanel::revealOnOpen);
  connect(live_, &LiveSourceFlow::statsChanged, this, &LivePanel::refresh);
  refresh();
}

void LivePanel::refresh() {
  using State = LiveSourceFlow::State;
  source_->setText(live_->state() == State::Idle ? tr("none (File > Open Source, Ctrl+L)")
                                                 : live_->description());
  switch (live_->state()) {
    case State::Idle:
      state_->setText(tr("No source open"));
      break;
    case State::Opening:
      state_->setText(tr("Opening..."));
      break;
    case State::Playing:
      state_->setText(live_->frozen() ? tr("Frozen at frame %1 (%2 of the last %3)")
                                             .arg(live_->shownFrame()
                                                      ? qlonglong(live_->shownFrame()->sequence)
                                                      : 0)
                                             .arg(live_->historyPosition() + 1)
                                             .arg(live_->historyLength())
                                      : live_->recording() ? tr("Playing, recording")
                                                           : tr("Playing"));
      break;
    case State::Stopped:
      state_->setText(live_->stoppedWhy());
      break;
  }
  counts_->setText(tr("%1 captured, %2 not shown (the newest won)")
                       .arg(live_->captured())
                       .arg(live_->dropped()));
  memory_->setText(tr("%1 held, %2 MiB")
                       .arg(live_->historySize())
                       .arg(live_->historyBytes() / double(1 << 20), 0, 'f', 1));
  const QString folder = live_->keepFolder();
  keepFolder_->setText(folder.isEmpty() ? tr("not chosen yet (asked on the first Keep)") : folder);
}

void LivePanel::revealOnOpen() {
  const auto state = live_->state();
  const bool opened = state == LiveSourceFlow::State::Opening ||
                      (state == LiveSourceFlow::State::Playing && live_->watchingFolder());
  if (!opened) return;
  // The dock is shown with the source, then the user's to close; tall enough for the
  // whole panel once the layout has settled.
  QDockWidget* dock = nullptr;
  for (QWidget* w = parentWidget(); w && !dock; w = w->parentWidget())
    dock = qobject_cast<QDockWidget*>(w);
  if (!dock) return;
  dock->setVisible(true);
  dock->raise();
  QTimer::singleShot(0, this, [this, dock] {
    if (auto* window = qobject_cast<QMainWindow*>(dock->parentWidget()))
      window->resizeDocks({dock}, {sizeHint().height() + 30}, Qt::Vertical);
  });
}

}  // namespace studio
