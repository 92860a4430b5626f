// A class's button in the palette: its swatch and "N name". When the toolbar is
// narrow the name is cut at its end ("1 oran..."), never its start, so the key and
// the name's beginning stay readable; the tooltip has the full name.
#pragma once

#include <QToolButton>

namespace studio {

class ClassButton : public QToolButton {
  Q_OBJECT
 public:
  explicit ClassButton(QWidget* parent = nullptr);

  /// Room for the swatch and a few characters: narrower than that, the toolbar
  /// overflows instead.
  QSize minimumSizeHint() const override;
  /// The text as drawn at the button's present width.
  QString shownText() const;

 protected:
  void paintEvent(QPaintEvent* event) override;
};

}  // namespace studio
