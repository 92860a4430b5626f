// The calibrate mode's clicks, one line each (class, frame, place, pixels), sorted by
// class: a click is removed with Delete or the button, and a double-click shows its
// frame.
#pragma once

#include <QWidget>

class QListWidget;
class QPushButton;

namespace studio {

class EditorDocument;
class FrameLibrary;

class SamplesPanel : public QWidget {
  Q_OBJECT
 public:
  SamplesPanel(EditorDocument* document, FrameLibrary* frames, QWidget* parent = nullptr);

  QListWidget* list() const { return list_; }
  /// Removes the click of the selected line.
  void removeSelected();

 protected:
  void keyPressEvent(QKeyEvent* event) override;

 private:
  void refresh();

  EditorDocument* document_;
  FrameLibrary* frames_;
  QListWidget* list_;
  QPushButton* remove_;
};

}  // namespace studio
