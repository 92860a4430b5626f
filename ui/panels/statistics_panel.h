// The statistics dock: for the current frame, the shares of none, ambiguous and
// resolved pixels and the blobs, and on request (a check box, remembered) the live
// segmentation's per-stage times (classify, group, vote, resolve, merge, blobs; last,
// min, max and mean since start). The times are off at first, so that the colour
// space above keeps room to paint cells in at 1280x800.
#pragma once

#include <QWidget>

class QCheckBox;
class QLabel;
class QTableWidget;

namespace studio {

class SegmentationPreview;

class StatisticsPanel : public QWidget {
  Q_OBJECT
 public:
  StatisticsPanel(SegmentationPreview* preview, QWidget* parent = nullptr);

 public slots:
  void refresh();

 signals:
  /// The stage times were shown or hidden: the panel's height changed.
  void stagesShown(bool shown);

 private:
  SegmentationPreview* preview_;
  QCheckBox* showStages_;
  QTableWidget* stages_;
  QLabel* shares_;
};

}  // namespace studio
