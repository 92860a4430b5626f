#include "dialogs/learn_dialog.h"

#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include "ctab/calibration_sim.h"
#include "ctab/evaluation.h"
#include "ctab/file_io.h"

#include "document/editor_document.h"
#include "document/frame_library.h"

namespace studio {
namespace {
// A line edit with a Browse button beside it.
QWidget* withBrowse(QLineEdit* edit, QPushButton* browse, QWidget* parent) {
  auto* row = new QWidget(parent);
  auto* layout = new QHBoxLayout(row);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(edit, 1);
  layout->addWidget(browse);
  return row;
}
}  // namespace

LearnDialog::LearnDialog(EditorDocument* document, FrameLibrary* frames, QWidget* parent)
    : QDialog(parent),
      document_(document),
      frames_(frames),
      truth_(new QLineEdit(this)),
      map_(new QLineEdit(this)),
      report_(new QLabel(this)),
      scores_(new QTableWidget(this)),
      take_(nullptr) {
  setObjectName("learnDialog");
  setWindowTitle(tr("Learn from labelled frames"));
  truth_->setObjectName("truthFolder");
  map_->setObjectName("truthMap");
  map_->setPlaceholderText(tr("optional: lines 'VALUE CLASS' and 'suffix FROM TO'"));
  auto* browseTruth = new QPushButton(tr("Browse..."), this);
  auto* browseMap = new QPushButton(tr("Browse..."), this);
  connect(browseTruth, &QPushButton::clicked, this, [this] {
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Ground truth folder"));
    if (!dir.isEmpty()) truth_->setText(dir);
  });
  connect(browseMap, &QPushButton::clicked, this, [this] {
    const QString file = QFileDialog::getOpenFileName(this, tr("Label mapping"));
    if (!file.isEmpty()) map_->setText(file);
  });
  auto* intro = new QLabel(
      tr("The open frames' ground truth (a label image STEM.pgm or STEM.png per frame, class "
         "bitsets, or mapped by the file) gives a table learned as ctab learn learns it. Its "
         "scores on these frames show before you take it; taking it is one undo step."),
      this);
  intro->setWordWrap(true);
  auto* form = new QFormLayout;
  form->addRow(tr("Truth folder"), withBrowse(truth_, browseTruth, this));
  form->addRow(tr("Label mapping"), withBrowse(map_, browseMap, this));
  auto* learnButton = new QPushButton(tr("&Learn"), this);
  learnButton->setObjectName("learnButton");
  connect(learnButton, &QPushButton::clicked, this, &LearnDialog::learn);
  report_->setObjectName("learnReport");
  report_->setWordWrap(true);
  scores_->setObjectName("learnScores");
  scores_->setColumnCount(3);
  scores_->setHorizontalHeaderLabels({tr("ambiguous"), tr("plain"), tr("mode filter")});
  scores_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  scores_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  scores_->setToolTip(
      tr("Each class's IoU against the truth, segmented as the robot would in "
         "each mode; the last row is their mean"));
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  take_ = buttons->button(QDialogButtonBox::Ok);
  take_->setText(tr("&Take This Table"));
  take_->setEnabled(false);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(intro);
  layout->addLayout(form);
  layout->addWidget(learnButton, 0, Qt::AlignLeft);
  layout->addWidget(report_);
  layout->addWidget(scores_, 1);
  layout->addWidget(buttons);
  resize(560, 560);
}

void LearnDialog::setTruthFolder(const QString& folder) {
  truth_->setText(folder);
}

void LearnDialog::setMapFile(const QString& file) {
  map_->setText(file);
}

void LearnDialog::learn() {
  learned_.reset();
  take_->setEnabled(false);
  scores_->setRowCount(0);
  const ctab::ClassSet& classes = document_->classes();
  std::optional<ctab::TruthMapping> mapping;
  if (!map_->text().isEmpty()) {
    auto bytes = ctab::readFileBytes(map_->text().toStdString(), ctab::kMaxTextFileBytes);
    if (!bytes) return report_->setText(QString::fromStdString(bytes.error().message));
    auto parsed = ctab::TruthMapping::parse(std::string(bytes->begin(), bytes->end()),
                                            map_->text().toStdString(), classes);
    if (!parsed) return report_->setText(QString::fromStdString(parsed.error().message));
    mapping = std::move(parsed.value());
  }
  std::vector<ctab::LabelledView> labelled;
  QStringList skipped;
  for (int i = 0; i < frames_->count(); ++i) {
    const Frame& frame = frames_->at(i);
    if (frame.live()) continue;  // no truth for a stream; keep the frame (K) to label it
    const QString stem = QFileInfo(frame.path).completeBaseName();
    auto truth = ctab::loadTruth(truth_->text().toStdString(), stem.toStdString(), mapping);
    if (!truth || truth->width != frame.view().width || truth->height != frame.view().height) {
      skipped << QFileInfo(frame.path).fileName();
      continue;
    }
    labelled.push_back({frame.view(), std::move(truth.value())});
  }
  framesUsed_ = static_cast<int>(labelled.size());
  if (labelled.empty())
    return report_->setText(tr("No open frame has its truth in %1 (%2 frames open)")
                                .arg(truth_->text())
                                .arg(frames_->count()));
  learned_ = ctab::learnTable(labelled);
  // Per class and mode, the IoU on these frames; the last row the mean.
  const ctab::SegmentationMode modes[] = {ctab::SegmentationMode::Ambiguous,
                                          ctab::SegmentationMode::Plain,
                                          ctab::SegmentationMode::ModeFilter};
  ctab::Evaluation evaluations[3];
  for (int m = 0; m < 3; ++m)
    evaluations[m] = ctab::evaluateTable(*learned_, modes[m], labelled);
  QStringList rows;
  for (int c = 0; c < classes.size(); ++c) {
    if (!evaluations[0].perClass[std::size_t(c)].present()) continue;
    rows << QString::fromStdString(classes.at(c).name);
    const int r = scores_->rowCount();
    scores_->insertRow(r);
    for (int m = 0; m < 3; ++m)
      scores_->setItem(r, m,
                       new QTableWidgetItem(
                           QString::number(evaluations[m].perClass[std::size_t(c)].iou(), 'f', 3)));
  }
  rows << tr("mean IoU");
  const int r = scores_->rowCount();
  scores_->insertRow(r);
  for (int m = 0; m < 3; ++m)
    scores_->setItem(r, m, new QTableWidgetItem(QString::number(evaluations[m].meanIou(), 'f', 3)));
  scores_->setVerticalHeaderLabels(rows);
  report_->setText(
      tr("Learned from %n frame(s), %1 cells classified%2", "", framesUsed_)
          .arg(ctab::kTableCells - ctab::computeStats(*learned_).none)
          .arg(skipped.isEmpty() ? QString() : tr("; without truth: %1").arg(skipped.join(", "))));
  take_->setEnabled(true);
}

}  // namespace studio
