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

QImage maskTint(const ctab::PixelMask& mask, const QColor& colour) {
  QImage image(mask.width(), mask.height(), QImage::Format_ARGB32_Premultiplied);
  image.fill(Qt::transparent);
  const QRgb rgb = qPremultiply(colour.rgba());
  for (int y = 0; y < mask.height(); ++y) {
    auto* line = reinterpret_cast<QRgb*>(image.scanLine(y));
    for (int x = 0; x < mask.width(); ++x)
      if (mask.contains(mask.left() + x, mask.top() + y)) line[x] = rgb;
  }
  return image;
}

}  // namespace studio
