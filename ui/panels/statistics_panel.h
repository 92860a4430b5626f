// The statistics dock: the live segmentation's per-stage times (classify, group,
// vote, resolve, merge, blobs; last, min, max and mean since start) and, for the
// current frame, the shares of none, ambiguous and resolved pixels and the blobs.
#pragma once

#include <QWidget>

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

 private:
  SegmentationPreview* preview_;
  QTableWidget* stages_;
  QLabel* shares_;
};

}  // namespace studio
