#include "dialogs/keep_folder_dialog.h"

#include <QDir>
#include <QFileInfo>
#include <QMessageBox>

namespace studio {

KeepFolderDialog::KeepFolderDialog(QWidget* parent, const QString& start)
    : QFileDialog(parent, tr("Keep folder: where K keeps live frames and Ctrl+R records them"),
                  start) {
  setObjectName("keepFolderDialog");
  setOption(QFileDialog::DontUseNativeDialog);  // the labels below are Qt's dialog's
  setOption(QFileDialog::ShowDirsOnly);
  setFileMode(QFileDialog::Directory);
  setLabelText(QFileDialog::FileName, tr("Keep folder (a new name is made):"));
  setLabelText(QFileDialog::Accept, tr("Use Folder"));
}

QString KeepFolderDialog::folder() const {
  return selectedFiles().isEmpty() ? QString() : selectedFiles().front();
}

void KeepFolderDialog::accept() {
  const QString chosen = folder();
  if (!chosen.isEmpty() && !QFileInfo(chosen).exists() && !QDir().mkpath(chosen)) {
    QMessageBox::warning(this, windowTitle(), tr("%1: cannot make this folder").arg(chosen));
    return;
  }
  QFileDialog::accept();
}

}  // namespace studio
