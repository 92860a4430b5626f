// The Cb x Cr slice of the table at one Y level: each cell in its true colour, the
// class colours over it at an adjustable opacity (ambiguous cells striped), and the
// current frame's colours of that level as hollow rings that leave the class visible.
// In CDT mode each class's rectangle at the level is outlined.
// Cb runs left to right, Cr bottom to top.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <QImage>
#include <QWidget>

#include "ctab/color_table.h"

namespace ctab {
class ColorDetectionTable;
}

namespace studio {

class CanvasTool;
struct CanvasEvent;
class EditorDocument;
class BrushState;

class SliceCanvas : public QWidget {
  Q_OBJECT
 public:
  SliceCanvas(EditorDocument* document, BrushState* brush, QWidget* parent = nullptr);

  int level() const { return level_; }
  void setLevel(int level);
  void setClassOpacity(double opacity);
  /// Pixel counts of the current frame per cell of the level shown, indexed
  /// (cb << 6) | cr as ctab::levelHistogram gives them (nullptr: no marks); the caller
  /// keeps them alive and gives new ones when the level changes.
  void setHistogram(const std::vector<std::uint32_t>* counts);
  const std::vector<std::uint32_t>* histogram() const { return histogram_; }
  /// Cells outlined in magenta (per cell index, non-zero: outlined), e.g. where a
  /// compared table differs; null for none.
  void setHighlighted(const std::vector<std::uint8_t>* cells);
  void setTool(CanvasTool* tool) { tool_ = tool; }
  /// The colours a brush on the frame reaches from: the cells its colour radius
  /// covers at this level are outlined (empty: none).
  void setReach(std::vector<ctab::Ycbcr> colours);
  const std::vector<ctab::Ycbcr>& reach() const { return reach_; }

  /// The view rectangle of cell (cb, cr).
  QRectF cellRect(int cb, int cr) const;
  /// The cell under a view position, or nullopt outside the grid.
  std::optional<QPoint> cellAt(QPointF viewPos) const;

  QSize sizeHint() const override { return {320, 320}; }
  /// Four screen pixels a cell at least, so that single cells can be painted in every
  /// layout the docks allow.
  QSize minimumSizeHint() const override;

 signals:
  void hovered(int cb, int cr);  ///< (-1, -1) when outside
  void levelStepped(int delta);  ///< the wheel asks for another level

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void leaveEvent(QEvent* event) override;

 private:
  QRectF gridRect() const;
  /// Maps cell coordinates (Cb, Cr; cell (cb, cr) spans [cb, cb + 1) x [cr, cr + 1))
  /// to the view, Cr upwards.
  QTransform cellToView() const;
  QPointF toCell(QPointF viewPos) const;  ///< continuous cell coordinates
  void rebuildTrueColours();
  void drawCdtOutlines(QPainter& painter, const ctab::ColorDetectionTable& cdt) const;
  CanvasEvent toolEvent(const QMouseEvent* event) const;

  EditorDocument* document_;
  BrushState* brush_;
  CanvasTool* tool_ = nullptr;
  int level_ = 32;
  double classOpacity_ = 0.6;
  QImage trueColours_;  ///< 64x64, the colour at each cell's centre
  const std::vector<std::uint32_t>* histogram_ = nullptr;
  const std::vector<std::uint8_t>* highlighted_ = nullptr;
  std::vector<ctab::Ycbcr> reach_;
  std::optional<QPoint> hoverCell_;
  bool toolActive_ = false;
};

}  // namespace studio
