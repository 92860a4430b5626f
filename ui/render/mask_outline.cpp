#include "render/mask_outline.h"

#include <QLineF>
#include <QPainter>
#include <QPen>
#include <QVector>

namespace studio {

void drawMaskOutline(QPainter& painter, const ctab::PixelMask& mask, const QTransform& toView,
                     const QColor& colour, double width) {
  if (mask.empty()) return;
  QVector<QLineF> lines;
  for (const ctab::MaskEdge& e : ctab::maskOutline(mask))
    lines << toView.map(QLineF(e.x0, e.y0, e.x1, e.y1));
  painter.save();
  painter.setRenderHint(QPainter::Antialiasing, false);  // crisp lines on pixel edges
  painter.setBrush(Qt::NoBrush);
  painter.setPen(QPen(QColor(0, 0, 0, 190), width + 2, Qt::SolidLine, Qt::SquareCap));
  painter.drawLines(lines);
  painter.setPen(QPen(colour, width, Qt::SolidLine, Qt::SquareCap));
  painter.drawLines(lines);
  painter.restore();
}

}  // namespace studio
