#include "panels/class_button.h"

#include <QStyleOptionToolButton>
#include <QStylePainter>

namespace studio {
namespace {
// The room the style puts around a tool button's icon and label.
constexpr int kPadding = 14;
}  // namespace

ClassButton::ClassButton(QWidget* parent) : QToolButton(parent) {
  setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Fixed);
}

QSize ClassButton::minimumSizeHint() const {
  const int start = fontMetrics().horizontalAdvance(text().left(3) + QChar(0x2026));
  return {iconSize().width() + start + kPadding, sizeHint().height()};
}

QString ClassButton::shownText() const {
  const int room = width() - iconSize().width() - kPadding;
  return fontMetrics().elidedText(text(), Qt::ElideRight, std::max(0, room));
}

void ClassButton::paintEvent(QPaintEvent*) {
  QStylePainter painter(this);
  QStyleOptionToolButton option;
  initStyleOption(&option);
  option.text = shownText();
  painter.drawComplexControl(QStyle::CC_ToolButton, option);
}

}  // namespace studio
