#include "views/slice_panel.h"

#include <QCheckBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QSlider>

#include "ctab/cell_histogram.h"

#include "document/frame_library.h"
#include "tools/cdt_edge_tool.h"
#include "tools/slice_brush_tool.h"
#include "views/slice_canvas.h"

namespace studio {

SlicePanel::SlicePanel(EditorDocument* document, BrushState* brush, QWidget* parent)
    : QWidget(parent),
      canvas_(new SliceCanvas(document, brush, this)),
      tool_(new SliceBrushTool(document, brush, this)),
      edgeTool_(new CdtEdgeTool(document, brush, tool_, this)),
      levelSlider_(new QSlider(Qt::Vertical, this)),
      levelLabel_(new QLabel(this)),
      opacitySlider_(new QSlider(Qt::Horizontal, this)),
      marks_(new QCheckBox(tr("Frame colours"), this)) {
  canvas_->setObjectName("sliceCanvas");
  canvas_->setTool(edgeTool_);
  canvas_->setToolTip(
      tr("Cb x Cr slice of the table at one Y level. Drag to paint the cells under the brush "
         "(colour radius, this level only); Alt+click picks a cell's classes; the wheel "
         "changes the level. In CDT mode, drag a rectangle's edge to move it."));
  levelSlider_->setRange(0, 63);
  levelSlider_->setValue(canvas_->level());
  levelSlider_->setToolTip(tr("Y level of the slice (0-63); also the mouse wheel over the slice"));
  levelLabel_->setObjectName("sliceLevelLabel");
  QFont bold = levelLabel_->font();
  bold.setBold(true);
  levelLabel_->setFont(bold);
  opacitySlider_->setRange(0, 100);
  opacitySlider_->setValue(60);
  opacitySlider_->setToolTip(tr("Opacity of the class colours over the cells' true colours"));
  marks_->setChecked(true);
  marks_->setToolTip(tr("Mark the current frame's colours of this level with rings"));

  auto* layout = new QGridLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(levelLabel_, 0, 0, 1, 2);
  layout->addWidget(canvas_, 1, 0);
  layout->addWidget(levelSlider_, 1, 1);
  auto* controls = new QHBoxLayout;
  controls->addWidget(new QLabel(tr("Class opacity"), this));
  controls->addWidget(opacitySlider_, 1);
  controls->addWidget(marks_);
  layout->addLayout(controls, 2, 0, 1, 2);
  layout->setRowStretch(1, 1);

  connect(levelSlider_, &QSlider::valueChanged, this, [this](int level) {
    canvas_->setLevel(level);
    tool_->setLevel(level);
    edgeTool_->setLevel(level);
    levelLabel_->setText(
        tr("Y level %1 / 63   (Y %2\u2013%3)").arg(level).arg(level * 4).arg(level * 4 + 3));
    updateMarks();
    emit levelChanged(level);
  });
  connect(canvas_, &SliceCanvas::levelStepped, this,
          [this](int delta) { setLevel(levelSlider_->value() + delta); });
  connect(canvas_, &SliceCanvas::hovered, this,
          [this](int cb, int cr) { emit hovered(levelSlider_->value(), cb, cr); });
  connect(opacitySlider_, &QSlider::valueChanged, this,
          [this](int v) { canvas_->setClassOpacity(v / 100.0); });
  connect(marks_, &QCheckBox::toggled, this, [this] { updateMarks(); });
  tool_->setLevel(canvas_->level());
  edgeTool_->setLevel(canvas_->level());
  levelLabel_->setText(tr("Y level %1 / 63   (Y %2\u2013%3)")
                           .arg(canvas_->level())
                           .arg(canvas_->level() * 4)
                           .arg(canvas_->level() * 4 + 3));
}

int SlicePanel::level() const {
  return levelSlider_->value();
}

void SlicePanel::setLevel(int level) {
  levelSlider_->setValue(level);
}

void SlicePanel::setFrame(const Frame* frame) {
  frame_ = frame;
  updateMarks();
}

void SlicePanel::updateMarks() {
  // Only the level shown, and only while marked: a live frame comes 30 times a second.
  const bool shown = frame_ && marks_->isChecked();
  if (shown) ctab::levelHistogram(frame_->view(), levelSlider_->value(), histogram_);
  canvas_->setHistogram(shown ? &histogram_ : nullptr);
}

}  // namespace studio
