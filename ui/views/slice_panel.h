// The colour-space dock: the slice canvas with its Y level (slider, wheel and the
// level in numbers), the class-colour opacity and the frame-colour marks toggle.
#pragma once

#include <cstdint>
#include <vector>

#include <QWidget>

class QCheckBox;
class QLabel;
class QSlider;

namespace studio {

class BrushState;
class CdtEdgeTool;
class EditorDocument;
class SliceBrushTool;
class SliceCanvas;
struct Frame;

class SlicePanel : public QWidget {
  Q_OBJECT
 public:
  SlicePanel(EditorDocument* document, BrushState* brush, QWidget* parent = nullptr);

  int level() const;
  void setLevel(int level);
  void setFrame(const Frame* frame);
  SliceCanvas* canvas() const { return canvas_; }
  SliceBrushTool* tool() const { return tool_; }
  CdtEdgeTool* edgeTool() const { return edgeTool_; }

 signals:
  void hovered(int yLevel, int cb, int cr);
  void levelChanged(int level);

 private:
  void updateMarks();
  SliceCanvas* canvas_;
  SliceBrushTool* tool_;
  CdtEdgeTool* edgeTool_;
  QSlider* levelSlider_;
  QLabel* levelLabel_;
  QSlider* opacitySlider_;
  QCheckBox* marks_;
  const Frame* frame_ = nullptr;
  std::vector<std::uint32_t> histogram_;
};

}  // namespace studio
