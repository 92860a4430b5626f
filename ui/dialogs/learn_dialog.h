// Learn from labelled frames (issue 22): the frames open now and their ground truth in
// a folder (the format of ctab eval and ctab learn, with a label mapping file when the
// dataset needs one) give the core's learned table, shown with its scores on those
// frames per class and mode before the user takes it.
#pragma once

#include <optional>

#include <QDialog>

#include "ctab/color_table.h"

class QLabel;
class QLineEdit;
class QPushButton;
class QTableWidget;

namespace studio {

class EditorDocument;
class FrameLibrary;

class LearnDialog : public QDialog {
  Q_OBJECT
 public:
  LearnDialog(EditorDocument* document, FrameLibrary* frames, QWidget* parent = nullptr);

  /// Learns from the open frames with the truth of the folder and map given; the
  /// table and its scores are shown, or why it cannot be learned.
  void learn();
  void setTruthFolder(const QString& folder);
  void setMapFile(const QString& file);
  /// The table learned (nullopt before learn() succeeds).
  const std::optional<ctab::ColorTable>& learned() const { return learned_; }
  /// How many frames had truth.
  int framesUsed() const { return framesUsed_; }

 private:
  EditorDocument* document_;
  FrameLibrary* frames_;
  QLineEdit* truth_;
  QLineEdit* map_;
  QLabel* report_;
  QTableWidget* scores_;
  QPushButton* take_;
  std::optional<ctab::ColorTable> learned_;
  int framesUsed_ = 0;
};

}  // namespace studio
