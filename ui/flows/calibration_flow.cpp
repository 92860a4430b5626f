#include "flows/calibration_flow.h"

#include <map>
#include <optional>

#include <QAction>
#include <QMainWindow>
#include <QStringList>
#include <QScopedValueRollback>

#include "ctab/brush_sampling.h"
#include "ctab/click_samples.h"

#include "actions/editor_actions.h"
#include "dialogs/learn_dialog.h"
#include "document/editor_document.h"
#include "document/frame_library.h"
#include "flows/notifier.h"
#include "panels/share_text.h"
#include "tools/brush_state.h"

namespace studio {

CalibrationFlow::CalibrationFlow(EditorDocument* document, FrameLibrary* frames, BrushState* brush,
                                 Notifier* notifier, QObject* parent)
    : QObject(parent), document_(document), frames_(frames), brush_(brush), notifier_(notifier) {
  connect(document_, &EditorDocument::clicksChanged, this, [this] {
    if (active_) rebuild();
  });
  // Merging shows the table's own cells where the clicks leave none: an undo or redo
  // of them while calibrating shows through (the preview's own signal is not one).
  connect(document_, &EditorDocument::cellsChanged, this, [this] {
    if (active_ && merge_ && !rebuilding_) rebuild();
  });
  connect(document_, &EditorDocument::clicksChanged, this, &CalibrationFlow::reportMissingFrames);
  connect(frames_, &FrameLibrary::framesChanged, this, &CalibrationFlow::reportMissingFrames);
  connect(document_, &EditorDocument::currentTableChanged, this, &CalibrationFlow::reportMissingFrames);
  connect(document_, &EditorDocument::documentReset, this, &CalibrationFlow::reportMissingFrames);
  // Another table, another document: its own clicks, and the mode ends unaccepted.
  connect(document_, &EditorDocument::currentTableChanged, this, [this] { setActive(false); });
  connect(document_, &EditorDocument::documentReset, this, [this] { setActive(false); });
}

void CalibrationFlow::bindActions(const EditorActions& a) {
  actions_ = &a;
  connect(a.calibrateMode, &QAction::toggled, this, &CalibrationFlow::setActive);
  connect(a.acceptCalibration, &QAction::triggered, this, &CalibrationFlow::accept);
  connect(a.leaveCalibration, &QAction::triggered, this, [this] { setActive(false); });
  connect(a.mergeCalibration, &QAction::toggled, this, &CalibrationFlow::setMerging);
  connect(a.learnFromFrames, &QAction::triggered, this, &CalibrationFlow::learnFromLabelledFrames);
  connect(this, &CalibrationFlow::activeChanged, this, [this](bool on) {
    const QSignalBlocker block(actions_->calibrateMode);
    actions_->calibrateMode->setChecked(on);
    actions_->acceptCalibration->setEnabled(on);
    actions_->leaveCalibration->setEnabled(on);  // Esc means nothing else then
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
  brush_->setCalibrating(on);  // a click's radius is its own, not the painting brush's
  if (on) {
    rebuild();
    notifier_->say(tr("Calibrate: click the objects of each class (Shift+click: none), Accept "
                      "(Ctrl+Return) to make it the table; C or Esc leaves"),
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
  const QScopedValueRollback<bool> guard(rebuilding_, true);
  const std::vector<ctab::ColourSample> samples = ctab::samplesOfClicks(document_->clicks());
  calibration_ = ctab::Autocalibration(samples, options_);
  candidate_ = merge_ ? ctab::mergeCalibration(calibration_.table(), document_->content().table)
                      : calibration_.table();
  qualities_ = ctab::teachQualities(samples, candidate_);
  document_->setCalibrationPreview(candidate_);
  emit rebuilt();
}

void CalibrationFlow::reportMissingFrames() {
  QStringList lines;
  if (frames_->fileCount() > 0) {  // before any frame is open, every click waits for one
    const std::vector<std::string> open = frames_->paths();
    std::map<std::string, int> missing;  // frame -> clicks, in path order
    for (const ctab::CalibrationClick& c : document_->clicks())
      if (!ctab::clickFrameIsOpen(c.frame, open)) ++missing[c.frame];
    for (const auto& [frame, clicks] : missing)
      lines << tr("%1: %n calibration click(s) on a frame that is not open (kept; open the frame, "
                  "or a folder with a frame of that name)", "", clicks)
                   .arg(QString::fromStdString(frame));
  }
  emit missingFramesChanged(lines);
}

std::optional<int> CalibrationFlow::taughtBit(bool none) const {
  if (none) return ctab::kNoClass;
  // The brush's class; of an ambiguous set, its first member.
  for (int bit = 0; bit < ctab::kMaxClasses; ++bit)
    if (brush_->classes() & (1u << bit)) return bit;
  return std::nullopt;  // no class chosen: nothing to teach
}

QString CalibrationFlow::taughtName(bool none) const {
  const std::optional<int> bit = taughtBit(none);
  if (!bit || *bit == ctab::kNoClass || *bit >= document_->classes().size()) return tr("none");
  return QString::fromStdString(document_->classes().at(*bit).name);
}

std::vector<ctab::ColourSample> CalibrationFlow::samplesOf(const ctab::PixelMask& pixels,
                                                           int bit) const {
  const Frame* frame = frames_->current();
  return frame ? ctab::colourSamplesOf(frame->view(), pixels, bit) : std::vector<ctab::ColourSample>{};
}

ctab::ClickEffect CalibrationFlow::effectOf(const ctab::PixelMask& pixels, bool none) const {
  const Frame* frame = frames_->current();
  const std::optional<int> bit = taughtBit(none);
  if (!active_ || !frame || !bit || pixels.empty()) return {};
  return effectOfSamples(samplesOf(pixels, *bit));
}

ctab::ClickEffect CalibrationFlow::effectOfSamples(const std::vector<ctab::ColourSample>& samples) const {
  return ctab::clickEffect(calibration_, merge_ ? &document_->content().table : nullptr, samples,
                           frames_->current()->view());
}

void CalibrationFlow::addClick(QPointF from, QPointF to, bool none) {
  const Frame* frame = frames_->current();
  if (!frame || !active_) return;
  const ctab::PixelMask pixels =
      ctab::selectStroke(frame->view(), from.x(), from.y(), to.x(), to.y(), brush_->dabOptions());
  const std::optional<int> bit = taughtBit(none);
  if (pixels.empty() || !bit) return;
  const std::vector<ctab::ColourSample> samples = samplesOf(pixels, *bit);
  const ctab::ClickEffect effect = effectOfSamples(samples);  // said once the click is in
  ctab::CalibrationClick click;
  click.frame = frame->path.toStdString();
  click.x = from.x();
  click.y = from.y();
  click.radius = brush_->imageRadius();
  click.classBit = *bit;
  for (const ctab::ColourSample& s : samples) click.colours.push_back(s.colour);
  document_->addClick(std::move(click));
  // Said after every click: a click that flips a wall is seen at once, and one that
  // changes nothing is not mistaken for a dead key.
  const QString name = taughtName(none);
  if (effect.cells.empty()) {
    notifier_->say(none ? tr("No cell changed: the clicked colours are already none")
                        : tr("No cell changed: the clicked colours already hold %1").arg(name),
                   6000);
    return;
  }
  notifier_->say(tr("Click taught %1: %n cell(s), %2 of the frame changed", "", int(effect.cells.size()))
                     .arg(name, shareText(effect.frameShare())),
                 6000);
}

bool CalibrationFlow::removeClickNear(QPointF pos, double reach) {
  const Frame* frame = frames_->current();
  if (!frame) return false;
  const std::optional<std::size_t> nearest =
      ctab::nearestClick(document_->clicks(), frame->path.toStdString(), pos.x(), pos.y(), reach,
                         frames_->paths());
  if (!nearest) return false;
  document_->removeClick(*nearest);
  return true;
}

void CalibrationFlow::accept() {
  if (!active_) return;
  const ctab::ColorTable result = candidate_;
  const int clicks = static_cast<int>(document_->clicks().size());
  document_->setCalibrationPreview(std::nullopt);  // the preview goes first: the step changes the real cells
  const int changed = document_->replaceCells(
      result, merge_ ? tr("Merge the calibration of %n click(s)", "", clicks)
                     : tr("Calibrate from %n click(s)", "", clicks));
  rebuild();  // still calibrating: the next click goes on from here
  notifier_->say(tr("Calibration accepted: %n cell(s) changed; still calibrating (C or Esc leaves)",
                    "", changed),
                 6000);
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
