#include "panels/help_overlay.h"

#include <QAction>
#include <QKeyEvent>
#include <QLabel>
#include <QPainter>
#include <QScrollArea>
#include <QScrollBar>
#include <QVBoxLayout>

namespace studio {
namespace {

const char* const kMouseBindings[][2] = {
    {"Drag", "Paint with the brush (image or slice)"},
    {"Shift+Drag", "Paint the colours of a rectangle (image or slice)"},
    {"Alt+Click", "Eyedropper: pick the classes under the cursor, move the slice to its Y"},
    {"Ctrl+Click class", "Add the class to an ambiguous set"},
    {"Wheel", "Zoom about the cursor (image); change the Y level (slice)"},
    {"Middle drag, Space+Drag", "Pan the image"},
    {"Drop files", "Open frames or a table"},
    {"C, then click", "Calibrate: the clicked object's colours teach the brush's class"},
    {"Shift+Click (calibrating)", "A colour to stay none; right-click removes a click"},
};
constexpr int kColumnWidth = 430;  // one binding's key and description, at a glance
constexpr int kMargin = 40;

}  // namespace

HelpOverlay::HelpOverlay(QWidget* parent)
    : QWidget(parent), scroll_(new QScrollArea(this)), list_(new QLabel(this)) {
  setObjectName("helpOverlay");
  setFocusPolicy(Qt::StrongFocus);
  list_->setObjectName("helpList");
  list_->setTextFormat(Qt::RichText);
  list_->setWordWrap(true);
  list_->setAlignment(Qt::AlignTop | Qt::AlignLeft);
  list_->setStyleSheet("QLabel { color: white; background: transparent; }");
  scroll_->setWidget(list_);
  scroll_->setWidgetResizable(true);
  scroll_->setFrameShape(QFrame::NoFrame);
  scroll_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  scroll_->setStyleSheet("QScrollArea, QScrollArea > QWidget > QWidget { background: transparent; }");
  scroll_->viewport()->installEventFilter(this);
  list_->installEventFilter(this);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(kMargin, 16, kMargin / 2, 16);
  layout->addWidget(scroll_);
  hide();
}

void HelpOverlay::setActions(const QList<QAction*>& actions) {
  actions_ = actions;
  columns_ = 0;
  rebuild();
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

void HelpOverlay::rebuild() {
  // Column-major, as a printed list reads: down the first column, then the next.
  const int columns = std::max(1, (width() - 2 * kMargin) / kColumnWidth);
  if (columns == columns_ && !list_->text().isEmpty()) return;
  columns_ = columns;
  const QStringList lines = bindings();
  const int rows = (lines.size() + columns - 1) / columns;
  QString html = "<h3>" + tr("Keys and mouse  (F1 or Esc closes)").toHtmlEscaped() +
                 "</h3><table cellspacing='0' cellpadding='3' width='100%'>";
  for (int r = 0; r < rows; ++r) {
    html += "<tr>";
    for (int c = 0; c < columns; ++c) {
      const int i = c * rows + r;
      const QStringList parts = i < lines.size() ? lines[i].split('\t') : QStringList{"", ""};
      html += QString("<td width='%1%' style='color:#ffd278'><b>%2</b></td>"
                      "<td width='%3%'>%4</td>")
                  .arg(35 / columns)
                  .arg(parts.value(0).toHtmlEscaped())
                  .arg(65 / columns)
                  .arg(parts.value(1).toHtmlEscaped());
    }
    html += "</tr>";
  }
  list_->setText(html + "</table>");
}

void HelpOverlay::toggle() {
  if (isVisible()) {
    hide();
    return;
  }
  setGeometry(parentWidget()->rect());
  rebuild();
  raise();
  show();
  setFocus();
}

void HelpOverlay::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  rebuild();
}

void HelpOverlay::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), QColor(0, 0, 0, 210));
}

bool HelpOverlay::eventFilter(QObject* watched, QEvent* event) {
  // A click anywhere on the list closes it, as on the overlay around it.
  if (event->type() == QEvent::MouseButtonPress) {
    hide();
    return true;
  }
  return QWidget::eventFilter(watched, event);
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
