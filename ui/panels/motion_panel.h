// The Motion dock: where the current frame's camera motion comes from (typed in, or
// a motion.json beside the frames), the model, and what to show: the corrected
// frame beside the recorded one, or the corrected blob centroids over it.
#pragma once

#include <QWidget>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;

namespace studio {

class MotionPreview;

class MotionPanel : public QWidget {
  Q_OBJECT
 public:
  MotionPanel(MotionPreview* motion, QWidget* parent = nullptr);

 private:
  void pushManual();
  void sync();

  MotionPreview* motion_;
  QComboBox* source_;
  QComboBox* model_;
  QDoubleSpinBox *pan_, *tilt_, *roll_, *focal_, *cx_, *cy_, *rate_, *reference_;
  QPushButton* load_;
  QLabel* status_;
  QCheckBox *image_, *centroids_;
};

}  // namespace studio
