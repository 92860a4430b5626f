#include "flows/calibration_flow.h"

#include <optional>

#include <QAction>
#include <QMainWindow>

#include "ctab/brush_sampling.h"
#include "ctab/click_samples.h"

#include "actions/editor_actions.h"
#include "dialogs/learn_dialog.h"
#include "document/editor_document.h"
#include "document/frame_library.h"
#include "flows/notifier.h"
#include "tools/brush_state.h"

namespace studio {

CalibrationFlow::CalibrationFlow(EditorDocument* document, FrameLibrary* frames, BrushState* brush,
                                 Notifier* notifier, QObject* parent)
    : QObject(parent), document_(document), frames_(frames), brush_(brush), notifier_(notifier) {
  connect(document_, &EditorDocument::clicksChanged, this, [this] {
    if (active_) rebuild();
  });
  // Another table, another document: its own clicks, and the mode ends unaccepted.
  connect(document_, &EditorDocument::currentTableChanged, this, [this] { setActive(false); });
  connect(document_, &EditorDocument::documentReset, this, [this] { setActive(false); });
}

void CalibrationFlow::bindActions(const EditorActions& a) {
  actions_ = &a;
  connect(a.calibrateMode, &QAction::toggled, this, &CalibrationFlow::setActive);
  connect(a.acceptCalibration, &QAction::triggered, this, &CalibrationFlow::accept);
  connect(a.mergeCalibration, &QAction::toggled, this, &CalibrationFlow::setMerging);
  connect(a.learnFromFrames, &QAction::triggered, this, &CalibrationFlow::learnFromLabelledFrames);
  connect(this, &CalibrationFlow::activeChanged, this, [this](bool on) {
    const QSignalBlocker block(actions_->calibrateMode);
    actions_->calibrateMode->setChecked(on);
    actions_->acceptCalibration->setEnabled(on);
  });
  a.acceptCalibration->setEnabled(false);
}

void CalibrationFlow::setActive(bool on) {
  if (on == active_) return;
  if (on && document_->isCdtMode()) {
    notifier_->say(tr("Calibrating makes free cells: leave CDT mode first (Ctrl+Shift+D)"), 6000);
    emit activeChanged(false);
    return;
  }
  active_ = on;
  if (on) {
    rebuild();
    notifier_->say(tr("Calibrate: click the objects of each class (Shift+click: none), Accept "
                      "(Ctrl+Return) to make it the table"),
                   8000);
  } else {
    document_->setCalibrationPreview(std::nullopt);  // the table's own cells again
    qualities_.clear();
    emit rebuilt();
  }
  emit activeChanged(on);
}

void CalibrationFlow::setMerging(bool merge) {
  if (merge == merge_) return;
  merge_ = merge;
  if (active_) rebuild();
}

void CalibrationFlow::rebuild() {
  const std::vector<ctab::ColourSample> samples = ctab::samplesOfClicks(document_->clicks());
  candidate_ = ctab::autocalibrate(samples, options_);
  if (merge_) candidate_ = ctab::mergeCalibration(candidate_, document_->content().table);
  qualities_ = ctab::teachQualities(samples, candidate_);
  document_->setCalibrationPreview(candidate_);
  emit rebuilt();
}

void CalibrationFlow::addClick(QPointF from, QPointF to, bool none) {
  const Frame* frame = frames_->current();
  if (!frame || !active_) return;
  const ctab::PixelMask pixels =
      ctab::selectStroke(frame->view(), from.x(), from.y(), to.x(), to.y(), brush_->dabOptions());
  if (pixels.empty()) return;
  // The brush's class; of an ambiguous set, its first member.
  int bit = 0;
  while (bit < ctab::kMaxClasses && !(brush_->classes() & (1u << bit)))
    ++bit;
  if (bit == ctab::kMaxClasses && !none) return;  // no class chosen: nothing to teach
  ctab::CalibrationClick click;
  click.frame = frame->path.toStdString();
  click.x = from.x();
  click.y = from.y();
  click.radius = brush_->imageRadius();
  click.classBit = none ? ctab::kNoClass : bit;
  for (const ctab::ColourSample& s : ctab::colourSamplesOf(frame->view(), pixels, click.classBit))
    click.colours.push_back(s.colour);
  document_->addClick(std::move(click));
}

bool CalibrationFlow::removeClickNear(QPointF pos, double reach) {
  const Frame* frame = frames_->current();
  if (!frame) return false;
  const std::optional<std::size_t> nearest =
      ctab::nearestClick(document_->clicks(), frame->path.toStdString(), pos.x(), pos.y(), reach);
  if (!nearest) return false;
  document_->removeClick(*nearest);
  return true;
}

void CalibrationFlow::accept() {
  if (!active_) return;
  const ctab::ColorTable result = candidate_;
  const int clicks = static_cast<int>(document_->clicks().size());
  setActive(false);  // the preview goes first: the step changes the real cells
  const int changed = document_->replaceCells(
      result, merge_ ? tr("Merge the calibration of %n click(s)", "", clicks)
                     : tr("Calibrate from %n click(s)", "", clicks));
  notifier_->say(tr("Calibration accepted: %n cell(s) changed", "", changed), 6000);
}

void CalibrationFlow::learnFromLabelledFrames() {
  if (frames_->count() == 0) {
    notifier_->error(
        tr("Open the labelled frames first (Ctrl+Shift+O): the table is learned "
           "from the frames open and their truth"));
    return;
  }
  setActive(false);
  LearnDialog dialog(document_, frames_, notifier_->window());
  if (dialog.exec() != QDialog::Accepted || !dialog.learned()) return;
  const int changed = document_->replaceCells(
      *dialog.learned(), tr("Learn from %n labelled frame(s)", "", dialog.framesUsed()));
  notifier_->say(tr("Learned table taken: %n cell(s) changed", "", changed), 6000);
}

}  // namespace studio
