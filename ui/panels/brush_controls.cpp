#include "panels/brush_controls.h"

#include <QAction>
#include <QKeyEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QSpinBox>
#include <QToolBar>

#include "tools/brush_state.h"

namespace studio {
namespace {

// A label and its spin box as one toolbar item.
QWidget* labelled(const QString& text, QSpinBox* spin) {
  auto* item = new QWidget;
  auto* layout = new QHBoxLayout(item);
  layout->setContentsMargins(4, 0, 2, 0);
  layout->setSpacing(4);
  if (!text.isEmpty()) layout->addWidget(new QLabel(text, item));
  layout->addWidget(spin);
  return item;
}

}  // namespace

BrushControls::BrushControls(BrushState* brush, QAction* connectedAction, QObject* parent)
    : QObject(parent),
      brush_(brush),
      connected_(connectedAction),
      imageRadius_(new QSpinBox),
      colourRadius_(new QSpinBox),
      tolerance_(new QSpinBox) {
  imageRadius_->setObjectName("imageRadius");
  imageRadius_->setRange(0, BrushState::kMaxImageRadius);
  imageRadius_->setSuffix(tr(" px"));
  colourRadius_->setObjectName("colourRadius");
  colourRadius_->setRange(0, BrushState::kMaxColourRadius);
  colourRadius_->setSuffix(tr(" cells"));
  colourRadius_->setToolTip(
      tr("Brush radius in table cells around each colour  ({ and }: Shift+[ and Shift+] on US "
         "keyboards)"));
  tolerance_->setObjectName("dabTolerance");
  tolerance_->setRange(0, BrushState::kMaxTolerance);
  tolerance_->setPrefix(QString::fromUtf8("\u00b1"));
  tolerance_->setSuffix(tr(" cells"));
  tolerance_->setToolTip(
      tr("Tolerance of a connected dab: how far (in cells of Y, Cb and Cr) a pixel's colour "
         "may be from the colour under the cursor for the dab to take it  (, and .)"));
  connect(imageRadius_, qOverload<int>(&QSpinBox::valueChanged), brush_,
          &BrushState::setImageRadius);
  connect(colourRadius_, qOverload<int>(&QSpinBox::valueChanged), brush_,
          &BrushState::setColourRadius);
  connect(tolerance_, qOverload<int>(&QSpinBox::valueChanged), brush_, &BrushState::setTolerance);
  connect(brush_, &BrushState::changed, this, &BrushControls::sync);
  for (QSpinBox* spin : {imageRadius_, colourRadius_, tolerance_}) {
    spin->setKeyboardTracking(false);  // a typed "12" is 12 at Return, not 1 first
    spin->installEventFilter(this);
  }
  sync();
}

bool BrushControls::eventFilter(QObject* watched, QEvent* event) {
  auto* spin = qobject_cast<QSpinBox*>(watched);
  if (spin && event->type() == QEvent::KeyPress) {
    const int key = static_cast<QKeyEvent*>(event)->key();
    if (key == Qt::Key_Return || key == Qt::Key_Enter || key == Qt::Key_Escape) {
      if (key == Qt::Key_Escape) sync();  // the typed value is dropped: the brush's again
      else spin->interpretText();         // the typed value is taken
      emit editingDone();
      return true;
    }
  }
  return QObject::eventFilter(watched, event);
}

void BrushControls::addTo(QToolBar* bar) {
  bar->addWidget(labelled(tr("Image radius"), imageRadius_));
  bar->addWidget(labelled(tr("Colour radius"), colourRadius_));
  bar->addAction(connected_);
  bar->addWidget(labelled(QString(), tolerance_));
}

void BrushControls::sync() {
  const QSignalBlocker b1(imageRadius_), b2(colourRadius_), b3(tolerance_);
  imageRadius_->setValue(brush_->imageRadius());
  imageRadius_->setToolTip(brush_->calibrating()
                               ? tr("Click radius in image pixels, the calibrate mode's own  ([ and ])")
                               : tr("Brush radius in image pixels  ([ and ])"));
  colourRadius_->setValue(brush_->colourRadius());
  tolerance_->setValue(brush_->tolerance());
  // "1 cell", "2 cells": a spin box's suffix does not follow its value by itself.
  colourRadius_->setSuffix(brush_->colourRadius() == 1 ? tr(" cell") : tr(" cells"));
  tolerance_->setSuffix(brush_->tolerance() == 1 ? tr(" cell") : tr(" cells"));
  // The tolerance means nothing to a dab that takes its whole disc.
  tolerance_->setEnabled(brush_->connectedOnly());
}

}  // namespace studio
