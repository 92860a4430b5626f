#include "views/slice_canvas.h"

#include <algorithm>
#include <cmath>

#include <QApplication>
#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>

#include "ctab/brush_sampling.h"
#include "ctab/image_io.h"

#include "document/editor_document.h"
#include "render/class_overlay.h"
#include "render/mask_outline.h"
#include "tools/brush_state.h"
#include "tools/canvas_tool.h"

namespace studio {
namespace {
constexpr int kSide = ctab::kTableSide;
constexpr int kAxisMargin = 18;  // room for the axis names
}  // namespace

SliceCanvas::SliceCanvas(EditorDocument* document, BrushState* brush, QWidget* parent)
    : QWidget(parent), document_(document), brush_(brush) {
  setMouseTracking(true);
  setCursor(Qt::CrossCursor);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);  // draws a square within
  connect(document_, &EditorDocument::tableChanged, this, qOverload<>(&QWidget::update));
  connect(document_, &EditorDocument::classesChanged, this, qOverload<>(&QWidget::update));
  connect(brush_, &BrushState::changed, this, qOverload<>(&QWidget::update));
  rebuildTrueColours();
}

void SliceCanvas::setLevel(int level) {
  level = std::clamp(level, 0, kSide - 1);
  if (level == level_) return;
  level_ = level;
  rebuildTrueColours();
  update();
}

void SliceCanvas::setClassOpacity(double opacity) {
  classOpacity_ = opacity;
  update();
}

void SliceCanvas::setHistogram(const std::vector<std::uint32_t>* counts) {
  histogram_ = counts;
  update();
}

void SliceCanvas::setHighlighted(const std::vector<std::uint8_t>* cells) {
  highlighted_ = cells;
  update();
}

void SliceCanvas::setReach(std::vector<ctab::Ycbcr> colours) {
  reach_ = std::move(colours);
  update();
}

QTransform SliceCanvas::cellToView() const {
  const QRectF g = gridRect();
  const double cell = g.width() / kSide;
  return QTransform(cell, 0, 0, -cell, g.left(), g.top() + kSide * cell);
}

void SliceCanvas::rebuildTrueColours() {
  // The colour at each cell's centre, converted by the core's BT.601 equations.
  std::vector<std::uint8_t> ycbcr(static_cast<std::size_t>(kSide) * kSide * 3);
  for (int cr = 0; cr < kSide; ++cr)
    for (int cb = 0; cb < kSide; ++cb) {
      std::uint8_t* p = &ycbcr[(static_cast<std::size_t>(cr) * kSide + cb) * 3];
      p[0] = static_cast<std::uint8_t>(level_ * 4 + 2);
      p[1] = static_cast<std::uint8_t>(cb * 4 + 2);
      p[2] = static_cast<std::uint8_t>(cr * 4 + 2);
    }
  const ctab::ImageView view{ctab::PixelFormat::Ycbcr444, ycbcr.data(), kSide, kSide, kSide * 3};
  const std::vector<std::uint8_t> rgb = ctab::toRgb(view);
  trueColours_ = QImage(kSide, kSide, QImage::Format_RGB888);
  for (int cr = 0; cr < kSide; ++cr)
    std::copy_n(&rgb[static_cast<std::size_t>(cr) * kSide * 3], kSide * 3,
                trueColours_.scanLine(cr));
}

QSize SliceCanvas::minimumSizeHint() const {
  const int side = 4 * kSide + kAxisMargin + 4;
  return {side, side};
}

QRectF SliceCanvas::gridRect() const {
  const double side = std::max(1, std::min(width(), height()) - kAxisMargin - 4);
  return QRectF(kAxisMargin, 2, side, side);
}

QRectF SliceCanvas::cellRect(int cb, int cr) const {
  const QRectF g = gridRect();
  const double cell = g.width() / kSide;
  return QRectF(g.left() + cb * cell, g.top() + (kSide - 1 - cr) * cell, cell, cell);
}

QPointF SliceCanvas::toCell(QPointF viewPos) const {
  const QRectF g = gridRect();
  const double cell = g.width() / kSide;
  return QPointF((viewPos.x() - g.left()) / cell, kSide - (viewPos.y() - g.top()) / cell);
}

std::optional<QPoint> SliceCanvas::cellAt(QPointF viewPos) const {
  const QPointF c = toCell(viewPos);
  const int cb = static_cast<int>(std::floor(c.x())), cr = static_cast<int>(std::floor(c.y()));
  if (cb < 0 || cr < 0 || cb >= kSide || cr >= kSide) return std::nullopt;
  return QPoint(cb, cr);
}

void SliceCanvas::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), palette().window());
  const QRectF g = gridRect();
  const ctab::ClassSet& classes = document_->classes();
  const ctab::ColorTable& table = document_->table();
  // True colours, flipped so that Cr grows upwards.
  painter.drawImage(g, trueColours_.mirrored(false, true));
  // Class colours over them; stripes make an ambiguous cell read as its members.
  ctab::ClassImage slice(kSide, kSide);
  for (int cr = 0; cr < kSide; ++cr)
    for (int cb = 0; cb < kSide; ++cb)
      slice.at(cb, kSide - 1 - cr) = table.cell(ctab::CellCoord{level_, cb, cr});
  const QImage classLayer = classOverlay(slice, classes, 1);
  painter.setOpacity(classOpacity_);
  painter.drawImage(g, classLayer);
  painter.setOpacity(1.0);
  const double cell = g.width() / kSide;
  painter.setRenderHint(QPainter::Antialiasing, true);
  // The frame's colours at this level: rings, so the class fill stays visible.
  if (histogram_) {
    for (int cb = 0; cb < kSide; ++cb)
      for (int cr = 0; cr < kSide; ++cr) {
        const std::uint32_t n = (*histogram_)[std::size_t(cb) << 6 | std::size_t(cr)];
        if (n == 0) continue;
        const QRectF r = cellRect(cb, cr);
        const double radius = cell * std::min(0.42, 0.18 + 0.04 * std::log2(1.0 + n));
        painter.setBrush(Qt::NoBrush);
        painter.setPen(QPen(QColor(0, 0, 0, 200), std::max(1.0, cell * 0.12)));
        painter.drawEllipse(r.center(), radius, radius);
        painter.setPen(QPen(QColor(255, 255, 255, 230), std::max(0.6, cell * 0.05)));
        painter.drawEllipse(r.center(), radius, radius);
      }
  }
  // Cells a compared table classifies differently: their outline, which leaves the
  // cells' own colours visible.
  if (highlighted_ && !highlighted_->empty()) {
    ctab::PixelMask differing(0, 0, kSide, kSide);
    for (int cb = 0; cb < kSide; ++cb)
      for (int cr = 0; cr < kSide; ++cr)
        if ((*highlighted_)[ctab::cellIndex(ctab::CellCoord{level_, cb, cr})])
          differing.insert(cb, cr);
    drawMaskOutline(painter, differing, cellToView(), QColor(255, 0, 255),
                    std::max(1.0, cell * 0.1));
  }
  if (const ctab::ColorDetectionTable* cdt = document_->cdt()) drawCdtOutlines(painter, *cdt);
  // How far the frame brush reaches in colour space: its colour radius around each
  // colour it takes, cut by this level.
  if (!reach_.empty())
    drawMaskOutline(painter, ctab::sliceReach(reach_, brush_->colourRadius(), level_), cellToView(),
                    QColor(255, 255, 120), std::max(1.0, cell * 0.12));
  if (tool_) tool_->paintFeedback(painter, cellToView());
  // The brush's footprint under the cursor.
  if (hoverCell_ && !(QApplication::keyboardModifiers() & Qt::ShiftModifier)) {
    const int rad = brush_->colourRadius();
    const QRectF a =
        cellRect(std::max(0, hoverCell_->x() - rad), std::min(kSide - 1, hoverCell_->y() + rad));
    const QRectF b =
        cellRect(std::min(kSide - 1, hoverCell_->x() + rad), std::max(0, hoverCell_->y() - rad));
    painter.setBrush(Qt::NoBrush);
    painter.setPen(QPen(Qt::black, 3));
    painter.drawRect(a.united(b));
    painter.setPen(QPen(Qt::white, 1));
    painter.drawRect(a.united(b));
  }
  painter.setPen(palette().windowText().color());
  painter.drawRect(g);
  painter.drawText(QRectF(g.left(), g.bottom(), g.width(), kAxisMargin),
                   Qt::AlignHCenter | Qt::AlignVCenter, tr("Cb \u2192"));
  painter.save();
  painter.translate(0, g.center().y());
  painter.rotate(-90);
  painter.drawText(QRectF(-g.height() / 2, 0, g.height(), kAxisMargin), Qt::AlignCenter,
                   tr("Cr \u2192"));
  painter.restore();
}

CanvasEvent SliceCanvas::toolEvent(const QMouseEvent* event) const {
  return CanvasEvent{toCell(event->localPos()), event->modifiers(),
                     kSide / std::max(1.0, gridRect().width())};
}

void SliceCanvas::drawCdtOutlines(QPainter& painter, const ctab::ColorDetectionTable& cdt) const {
  // Each class's rectangle at this level, in its colour over a dark halo; the brush's
  // classes drawn last and thicker, since their edges are the ones a press grabs first.
  const QRectF g = gridRect();
  const double valuePixels = g.width() / 256.0;
  const int level = ctab::cdtLevelOfCellY(level_);
  const ctab::ClassSet& classes = cdt.classes();
  painter.setBrush(Qt::NoBrush);
  for (int pass = 0; pass < 2; ++pass)
    for (int c = 0; c < classes.size(); ++c) {
      const bool chosen = (brush_->classes() >> c) & 1u;
      if (chosen != (pass == 1)) continue;
      const auto& r = cdt.rect(c, level);
      if (!r) continue;
      const QRectF outline(
          QPointF(g.left() + r->cbMin * valuePixels, g.bottom() - (r->crMax + 1) * valuePixels),
          QPointF(g.left() + (r->cbMax + 1) * valuePixels, g.bottom() - r->crMin * valuePixels));
      const double width = chosen ? 3.0 : 2.0;
      painter.setPen(QPen(QColor(0, 0, 0, 200), width + 2));
      painter.drawRect(outline);
      painter.setPen(QPen(toQColor(classes.at(c).color), width));
      painter.drawRect(outline);
    }
}

void SliceCanvas::mousePressEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton || !tool_) return;
  // A press outside the grid does nothing: no stray cells from a mis-click beside it.
  if (!cellAt(event->localPos())) return;
  toolActive_ = true;
  tool_->press(toolEvent(event));
}

void SliceCanvas::mouseMoveEvent(QMouseEvent* event) {
  hoverCell_ = cellAt(event->localPos());
  if (toolActive_)
    tool_->move(toolEvent(event));
  else if (tool_)
    setCursor(tool_->cursorAt(toolEvent(event)));
  emit hovered(hoverCell_ ? hoverCell_->x() : -1, hoverCell_ ? hoverCell_->y() : -1);
  update();
}

void SliceCanvas::mouseReleaseEvent(QMouseEvent* event) {
  if (event->button() == Qt::LeftButton && toolActive_) {
    toolActive_ = false;
    tool_->release(toolEvent(event));
  }
}

void SliceCanvas::wheelEvent(QWheelEvent* event) {
  const int steps = event->angleDelta().y() / 120;
  if (steps != 0) emit levelStepped(steps);
  event->accept();
}

void SliceCanvas::leaveEvent(QEvent*) {
  hoverCell_.reset();
  emit hovered(-1, -1);
  update();
}

}  // namespace studio
