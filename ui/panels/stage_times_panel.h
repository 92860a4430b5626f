// The live segmentation's per-stage times (classify, group, vote, resolve, merge,
// blobs; last, min, max and mean since start), in a dock tab of their own: beside the
// statistics they took the height the colour space needs to paint cells in.
#pragma once

#include <QWidget>

class QTableWidget;

namespace studio {

class SegmentationPreview;

class StageTimesPanel : public QWidget {
  Q_OBJECT
 public:
  StageTimesPanel(SegmentationPreview* preview, QWidget* parent = nullptr);

  /// The height that shows every row.
  QSize sizeHint() const override;

 public slots:
  void refresh();

 private:
  SegmentationPreview* preview_;
  QTableWidget* stages_;
};

}  // namespace studio
