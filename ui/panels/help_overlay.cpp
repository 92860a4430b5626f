#include "panels/help_overlay.h"

#include <QAction>
#include <QKeyEvent>
#include <QPainter>

namespace studio {
namespace {

const char* const kMouseBindings[][2] = {
    {"Drag", "Paint with the brush (image or slice)"},
    {"Shift+Drag", "Paint the colours of a rectangle of the image"},
    {"Alt+Click", "Eyedropper: pick the classes under the cursor, move the slice to its Y"},
    {"Ctrl+Click class", "Add the class to an ambiguous set"},
    {"Wheel", "Zoom about the cursor (image); change the Y level (slice)"},
    {"Middle drag, Space+Drag", "Pan the image"},
    {"Drop files", "Open frames or a table"},
};

}  // namespace

HelpOverlay::HelpOverlay(QWidget* parent) : QWidget(parent) {
  setObjectName("helpOverlay");
  setFocusPolicy(Qt::StrongFocus);
  hide();
}

QStringList HelpOverlay::bindings() const {
  QStringList lines;
  for (const QAction* a : actions_) {
    if (a->shortcuts().isEmpty()) continue;
    QStringList keys;
    for (const QKeySequence& k : a->shortcuts())
      keys << k.toString(QKeySequence::NativeText);
    lines << keys.join(", ") + "\t" + QString(a->text()).remove('&');
  }
  for (const auto& m : kMouseBindings)
    lines << QString::fromLatin1(m[0]) + "\t" + tr(m[1]);
  return lines;
}

void HelpOverlay::toggle() {
  if (isVisible()) {
    hide();
    return;
  }
  setGeometry(parentWidget()->rect());
  raise();
  show();
  setFocus();
}

void HelpOverlay::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), QColor(0, 0, 0, 200));
  const QStringList lines = bindings();
  QFont font = p.font();
  const int columns = 2;
  const int perColumn = (lines.size() + columns - 1) / columns;
  const int lineHeight = p.fontMetrics().height() + 3;
  const int columnWidth = (width() - 80) / columns;
  font.setBold(true);
  p.setFont(font);
  p.setPen(Qt::white);
  p.drawText(QRect(40, 16, width() - 80, lineHeight + 8), Qt::AlignLeft,
             tr("Keys and mouse  (F1 or Esc closes)"));
  font.setBold(false);
  p.setFont(font);
  for (int i = 0; i < lines.size(); ++i) {
    const QStringList parts = lines[i].split('\t');
    const int x = 40 + (i / perColumn) * columnWidth;
    const int y = 24 + lineHeight * 2 + (i % perColumn) * lineHeight;
    p.setPen(QColor(255, 210, 120));
    p.drawText(QRect(x, y, columnWidth / 3 + 20, lineHeight), Qt::AlignLeft, parts.value(0));
    p.setPen(Qt::white);
    p.drawText(QRect(x + columnWidth / 3 + 24, y, columnWidth * 2 / 3 - 30, lineHeight),
               Qt::AlignLeft, parts.value(1));
  }
}

void HelpOverlay::mousePressEvent(QMouseEvent*) {
  hide();
}

void HelpOverlay::keyPressEvent(QKeyEvent* event) {
  if (event->key() == Qt::Key_Escape || event->key() == Qt::Key_F1)
    hide();
  else
    QWidget::keyPressEvent(event);
}

}  // namespace studio
