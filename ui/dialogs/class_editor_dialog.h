// The class editor: the table's classes in bit order with their key, display colour
// and cell count; rename (in place), recolour, add, remove and reorder them. Each
// change is one undoable command of the document, applied at once (the window stays
// live behind it); a refused name says why under the list and changes nothing.
#pragma once

#include <QDialog>

class QLabel;
class QPushButton;
class QTableWidget;
class QTableWidgetItem;

namespace studio {

class EditorDocument;

class ClassEditorDialog : public QDialog {
  Q_OBJECT
 public:
  explicit ClassEditorDialog(EditorDocument* document, QWidget* parent = nullptr);

  QTableWidget* table() const { return table_; }
  /// The bit of the selected class, or -1.
  int currentBit() const;
  void selectBit(int bit);

  // The buttons' actions, also for tests that drive them without the dialogs.
  void addNamed(const QString& name);
  void removeCurrent(bool askFirst = true);
  void moveCurrent(int delta);
  void recolourCurrent();

 protected:
  void showEvent(QShowEvent* event) override;

 private:
  void refresh();
  void renamed(QTableWidgetItem* item);
  void showProblem(const QString& message);
  void updateButtons();

  EditorDocument* document_;
  QTableWidget* table_;
  QLabel* problem_;
  QPushButton *add_, *remove_, *up_, *down_, *colour_;
  bool refreshing_ = false;
};

}  // namespace studio
