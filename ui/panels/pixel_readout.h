// The status bar's readout of what is under the cursor: over the frame a pixel's
// position, Y Cb Cr, its cell's classes and, over an ambiguous region, its perimeter
// votes and what it resolved to (Segmenter::explain); over the slice a cell's levels
// and classes. It follows every change of what is under a still cursor (an undo,
// another frame, the preview catching up).
#pragma once

#include <optional>

#include <QLabel>

namespace studio {

class EditorDocument;
class FrameLibrary;
class SegmentationPreview;

class PixelReadout : public QLabel {
  Q_OBJECT
 public:
  PixelReadout(EditorDocument* document, FrameLibrary* frames, SegmentationPreview* preview,
               QWidget* parent = nullptr);

 public slots:
  /// The image pixel under the cursor; (-1, -1) when it left the image.
  void showPixel(QPoint pixel);
  /// The slice cell under the cursor; cb < 0 when it left the slice.
  void showCell(int level, int cb, int cr);
  /// The same place again, after what is there changed.
  void refresh();

 private:
  EditorDocument* document_;
  FrameLibrary* frames_;
  SegmentationPreview* preview_;
  std::optional<QPoint> pixel_;
  struct Cell {
    int level, cb, cr;
  };
  std::optional<Cell> cell_;
};

}  // namespace studio
