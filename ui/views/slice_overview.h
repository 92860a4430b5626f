// All 64 Y levels of the table at once, as an 8x8 grid of small Cb x Cr slices
// (SSL-Vision's strength): where each class lives across the levels at a glance.
// Clicking a slice opens it in the colour-space view.
#pragma once

#include <vector>

#include <QImage>
#include <QWidget>

namespace studio {

class EditorDocument;

class SliceOverview : public QWidget {
  Q_OBJECT
 public:
  explicit SliceOverview(EditorDocument* document, QWidget* parent = nullptr);

  void setCurrentLevel(int level);
  /// The tile of a level, in widget coordinates.
  QRect tileRect(int level) const;
  /// The class picture of one level, 64x64 (Cr grows upwards, as in the slice view).
  const QImage& tile(int level) const;

  QSize sizeHint() const override { return {280, 280}; }
  QSize minimumSizeHint() const override { return {140, 140}; }

 signals:
  void levelChosen(int level);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;

 private:
  void rebuild() const;

  EditorDocument* document_;
  // Rebuilt when next drawn: while the tab is hidden, edits cost nothing here.
  mutable std::vector<QImage> tiles_;
  mutable bool stale_ = true;
  int current_ = 32;
};

}  // namespace studio
