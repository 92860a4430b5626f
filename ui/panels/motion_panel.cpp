#include "panels/motion_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>

#include "preview/motion_preview.h"

namespace studio {
namespace {

QDoubleSpinBox* spin(QWidget* parent, double lo, double hi, double value, const QString& suffix,
                     int decimals, const QString& tip) {
  auto* s = new QDoubleSpinBox(parent);
  s->setRange(lo, hi);
  s->setDecimals(decimals);
  s->setValue(value);
  s->setSuffix(suffix);
  s->setToolTip(tip);
  s->setFocusPolicy(Qt::ClickFocus);  // digits typed over the image stay class keys
  return s;
}

}  // namespace

MotionPanel::MotionPanel(MotionPreview* motion, QWidget* parent)
    : QWidget(parent),
      motion_(motion),
      source_(new QComboBox(this)),
      model_(new QComboBox(this)),
      pan_(spin(this, -2000, 2000, 0, tr(" °/s"), 1,
                tr("The head's pan rate while the frame was taken (> 0 turns left)"))),
      tilt_(spin(this, -2000, 2000, 0, tr(" °/s"), 1, tr("The head's tilt rate (> 0 looks down)"))),
      roll_(spin(this, -2000, 2000, 0, tr(" °/s"), 1, tr("The camera's roll rate"))),
      focal_(spin(this, 0, 10000, 0, tr(" px"), 1,
                  tr("Focal length in pixels; 0 guesses a 58-degree lens"))),
      cx_(spin(this, -1, 100000, -1, tr(" px"), 1,
               tr("Optical centre x in pixels; -1 is the frame's centre"))),
      cy_(spin(this, -1, 100000, -1, tr(" px"), 1,
               tr("Optical centre y in pixels; -1 is the frame's centre"))),
      rate_(spin(this, 1, 1000, 30, tr(" Hz"), 1,
                 tr("Frames per second: one frame's rows take 1/rate"))),
      reference_(spin(this, 0, 1, 0.75, QString(), 2,
                      tr("Fraction of the frame recorded when the orientation was measured"))),
      load_(new QPushButton(tr("Load..."), this)),
      status_(new QLabel(this)),
      image_(new QCheckBox(tr("Corrected frame beside the recorded one"), this)),
      centroids_(new QCheckBox(tr("Corrected blob centroids"), this)) {
  source_->setObjectName("motionSource");
  source_->addItems({tr("None"), tr("Typed in"), tr("motion.json")});
  source_->setToolTip(tr("Where the camera's motion during the frame comes from"));
  model_->setObjectName("motionModel");
  model_->addItems({tr("Paper (equation 1)"), tr("Exact rotation")});
  model_->setToolTip(
      tr("Röfer's first-order model, or each row's own orientation (roll included)"));
  pan_->setObjectName("motionPan");
  tilt_->setObjectName("motionTilt");
  cx_->setObjectName("motionCx");
  cy_->setObjectName("motionCy");
  image_->setObjectName("motionShowImage");
  centroids_->setObjectName("motionShowCentroids");
  status_->setObjectName("motionStatus");
  status_->setWordWrap(true);
  load_->setToolTip(
      tr("Read a motion file: a camera and each frame's orientations (docs/COMPENSATION.md)"));
  image_->setToolTip(tr("The split view shows the frame as if it had been taken at once"));
  centroids_->setToolTip(tr("A line from each blob's recorded centroid to its corrected one"));
  for (QWidget* w : std::initializer_list<QWidget*>{source_, model_, load_, image_, centroids_})
    w->setFocusPolicy(Qt::ClickFocus);
  // Compact rows: the dock shares the right column with the colour space.
  auto row = [this](std::initializer_list<std::pair<QString, QWidget*>> items) {
    auto* line = new QHBoxLayout;
    for (const auto& [label, widget] : items) {
      if (!label.isEmpty()) line->addWidget(new QLabel(label, this));
      line->addWidget(widget, 1);
    }
    return line;
  };
  auto* form = new QFormLayout(this);
  form->setContentsMargins(4, 4, 4, 4);
  form->addRow(tr("Motion"), row({{QString(), source_}, {QString(), load_}}));
  form->addRow(tr("Pan"), row({{QString(), pan_}, {tr("Tilt"), tilt_}}));
  form->addRow(tr("Roll"), row({{QString(), roll_}, {tr("f"), focal_}}));
  form->addRow(tr("cx"), row({{QString(), cx_}, {tr("cy"), cy_}}));
  form->addRow(tr("Rate"), row({{QString(), rate_}, {tr("Ref."), reference_}}));
  form->addRow(tr("Model"), model_);
  form->addRow(image_);
  form->addRow(centroids_);
  form->addRow(status_);
  connect(source_, qOverload<int>(&QComboBox::currentIndexChanged), this,
          [this](int i) { motion_->setSource(static_cast<MotionSource>(i)); });
  connect(model_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this](int i) {
    motion_->setModel(i == 0 ? ctab::CompensationModel::Paper : ctab::CompensationModel::Exact);
  });
  cx_->setSpecialValueText(tr("centre"));
  cy_->setSpecialValueText(tr("centre"));
  for (QDoubleSpinBox* s : {pan_, tilt_, roll_, focal_, cx_, cy_, rate_, reference_})
    connect(s, qOverload<double>(&QDoubleSpinBox::valueChanged), this, &MotionPanel::pushManual);
  connect(image_, &QCheckBox::toggled, motion_, &MotionPreview::setShowCorrectedImage);
  connect(centroids_, &QCheckBox::toggled, motion_, &MotionPreview::setShowCorrectedCentroids);
  connect(load_, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Load camera motion"), QString(),
                                                      tr("Motion files (*.json)"));
    if (!path.isEmpty()) motion_->loadFile(path);
  });
  connect(motion_, &MotionPreview::changed, this, &MotionPanel::sync);
  sync();
}

void MotionPanel::pushManual() {
  ManualMotion m;
  m.panRateDegPerS = pan_->value();
  m.tiltRateDegPerS = tilt_->value();
  m.rollRateDegPerS = roll_->value();
  m.f = focal_->value();
  m.cx = cx_->value();
  m.cy = cy_->value();
  m.frameRate = rate_->value();
  m.refFraction = reference_->value();
  motion_->setManual(m);
  if (motion_->source() == MotionSource::None) source_->setCurrentIndex(int(MotionSource::Manual));
}

void MotionPanel::sync() {
  const QSignalBlocker a(source_), b(model_);
  source_->setCurrentIndex(static_cast<int>(motion_->source()));
  model_->setCurrentIndex(motion_->model() == ctab::CompensationModel::Paper ? 0 : 1);
  const bool manual = motion_->source() == MotionSource::Manual;
  for (QDoubleSpinBox* s : {pan_, tilt_, roll_, focal_, rate_, reference_})
    s->setEnabled(manual);
  QString text;
  if (!motion_->problem().isEmpty())
    text = motion_->problem();
  else if (motion_->source() == MotionSource::File)
    text =
        motion_->motion()
            ? tr("From %1").arg(QFileInfo(motion_->filePath()).fileName())
            : tr("%1 has no motion for this frame").arg(QFileInfo(motion_->filePath()).fileName());
  else if (motion_->motion())
    text = tr("alpha %1°, beta %2° over the frame")
               .arg(motion_->motion()->alpha() * 57.29577951308232, 0, 'f', 2)
               .arg(motion_->motion()->beta() * 57.29577951308232, 0, 'f', 2);
  status_->setText(text);
}

}  // namespace studio
