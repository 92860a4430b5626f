// The brush's sizes in the toolbar: image radius (pixels), colour radius (cells) and,
// beside them, whether a dab takes only the pixels joined to the cursor's and within
// which colour tolerance (cells). They follow the brush state both ways. Each control
// is a toolbar item of its own, so that a narrow window hides only the last ones.
// Return, Enter or Escape in one of them ends the edit (editingDone), so that the
// window can give the keys back to the canvas: a focused spin box eats digits and [ ].
#pragma once

#include <QObject>

class QAction;
class QSpinBox;
class QToolBar;

namespace studio {

class BrushState;

class BrushControls : public QObject {
  Q_OBJECT
 public:
  /// @param connectedAction the checkable action that switches Connected dabs
  BrushControls(BrushState* brush, QAction* connectedAction, QObject* parent = nullptr);

  /// Adds the controls to a toolbar, which then owns their widgets.
  void addTo(QToolBar* bar);

  QSpinBox* imageRadius() const { return imageRadius_; }
  QSpinBox* colourRadius() const { return colourRadius_; }
  QSpinBox* tolerance() const { return tolerance_; }

 signals:
  /// Return, Enter or Escape in a spin box: the value is taken (Escape: put back).
  void editingDone();

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void sync();

  BrushState* brush_;
  QAction* connected_;
  QSpinBox* imageRadius_;
  QSpinBox* colourRadius_;
  QSpinBox* tolerance_;
};

}  // namespace studio
