// The calibrate mode's clicks, one line each (class, frame, place, pixels), newest
// first, with a class filter: a click is removed with Delete or the button, a
// double-click shows its frame (found by path, or by name when the folder moved), and
// a line above the list names the frame on screen. Clicks whose frame is not open are
// listed in grey.
#pragma once

#include <QWidget>

class QComboBox;
class QLabel;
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
  void refreshFilter();
  void showShownFrame();

  EditorDocument* document_;
  FrameLibrary* frames_;
  QLabel* shown_;
  QComboBox* filter_;
  QListWidget* list_;
  QPushButton* remove_;
};

}  // namespace studio
