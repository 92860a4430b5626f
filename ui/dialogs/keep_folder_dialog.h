// Where the live source's kept (K) and recorded (Ctrl+R) frames go: Qt's own folder
// dialog, saying what the folder is for, that makes a typed folder that does not exist
// yet (the plain directory dialog refuses it).
#pragma once

#include <QFileDialog>

namespace studio {

class KeepFolderDialog : public QFileDialog {
  Q_OBJECT
 public:
  KeepFolderDialog(QWidget* parent, const QString& start);

  /// The chosen folder (existing once accepted), or "".
  QString folder() const;

 public slots:
  void accept() override;
};

}  // namespace studio
