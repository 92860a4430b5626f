// The statistics dock: for the current frame, the shares of none, ambiguous and
// resolved pixels and the blobs, three short lines read at a glance.
#pragma once

#include <QWidget>

class QLabel;

namespace studio {

class SegmentationPreview;

class StatisticsPanel : public QWidget {
  Q_OBJECT
 public:
  StatisticsPanel(SegmentationPreview* preview, QWidget* parent = nullptr);

 public slots:
  void refresh();

 private:
  SegmentationPreview* preview_;
  QLabel* shares_;
};

}  // namespace studio
