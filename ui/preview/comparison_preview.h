// The document compared with another table, as `ctab diff` compares them: the cells
// that differ (highlighted in the slice view) and the current frame's pixels whose
// class would change (an overlay on the image). It follows every edit. Each table of
// a set keeps its own comparison: showing another table sets the shown one's aside
// and takes up the other's, against the compared table as it is by then.
#pragma once

#include <map>
#include <optional>

#include <QImage>
#include <QObject>
#include <QString>

#include "ctab/pixel_mask.h"
#include "ctab/table_comparison.h"
#include "ctab/table_document.h"

namespace studio {

class EditorDocument;
class SegmentationPreview;

class ComparisonPreview : public QObject {
  Q_OBJECT
 public:
  ComparisonPreview(EditorDocument* document, SegmentationPreview* preview,
                    QObject* parent = nullptr);

  /// Compares the current table with `other`, named `name` in messages; a table of the
  /// same document gives its id, so that its later edits are seen when taken up again.
  void compareWith(const ctab::TableDocument& other, const QString& name, int otherTableId = -1);
  /// Ends the current table's comparison.
  void clear();
  /// Ends every table's comparison (a new document).
  void forgetAll();
  /// The document now shows table `toId` instead of `fromId`.
  void tableShown(int fromId, int toId);
  /// Which table has the cells that ctab diff's "+N -M" count, in the tables' names.
  QString legend() const;
  bool active() const { return other_.has_value(); }
  const QString& name() const { return name_; }
  const ctab::TableComparison& comparison() const { return comparison_; }
  /// ctab diff's text for the two tables.
  QString summary() const;
  /// A light magenta tint where the frame's pixels would change class (null when
  /// inactive): the class colours stay readable through it.
  const QImage& pixelOverlay() const { return overlay_; }
  /// Those pixels as a set, for their outline.
  const ctab::PixelMask& pixelMask() const { return pixels_; }
  /// Per cell index: 1 where the tables differ (empty when inactive).
  const std::vector<std::uint8_t>& differingCells() const { return cells_; }

 signals:
  void changed();

 private:
  void recomputeCells();
  void recomputePixels();

  struct Target {
    ctab::TableDocument other;
    QString name;
    int otherTableId = -1;
  };
  EditorDocument* document_;
  SegmentationPreview* preview_;
  std::optional<ctab::TableDocument> other_;
  QString name_;
  int otherTableId_ = -1;
  /// The comparisons of the tables not shown, by table id.
  std::map<int, Target> parked_;
  ctab::TableComparison comparison_;
  std::vector<std::uint8_t> cells_;
  QImage overlay_;
  ctab::PixelMask pixels_;
};

}  // namespace studio
