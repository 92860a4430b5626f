#include "flows/document_files.h"

#include <QAction>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QLocale>
#include <QMainWindow>
#include <QMenu>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>

#include "ctab/file_io.h"
#include "ctab/formats/foreign_table.h"
#include "ctab/table_io.h"

#include "actions/editor_actions.h"
#include "dialogs/metadata_dialog.h"
#include "dialogs/raw_format_dialog.h"
#include "document/autosave.h"
#include "document/editor_document.h"
#include "flows/notifier.h"

namespace studio {
namespace {
constexpr int kRecentFiles = 8;
const char* const kTableFilter = QT_TRANSLATE_NOOP("DocumentFiles", "Colour tables (*.ctab)");
const char* const kCdtFilter =
    QT_TRANSLATE_NOOP("DocumentFiles", "Colour Detection Tables, rectangles (*.cdt)");
const char* const kOpenFilter =
    QT_TRANSLATE_NOOP("DocumentFiles", "Colour tables (*.ctab *.cdt);;All files (*)");

bool isCdtPath(const QString& path) {
  return ctab::formatFromPath(path.toStdString()) == ctab::TableFormat::Cdt;
}
}  // namespace

DocumentFiles::DocumentFiles(EditorDocument* document, FrameLibrary* frames, Autosave* autosave,
                             Notifier* notifier, QObject* parent)
    : QObject(parent), document_(document), frames_(frames), autosave_(autosave), notifier_(notifier) {
  frames_->setRawFormatProvider([this](const QString& folder, const QString& sample) {
    return askRawFormat(folder, sample);
  });
}

void DocumentFiles::bindActions(const EditorActions& a, QMenu* recentMenu) {
  recentMenu_ = recentMenu;
  connect(a.newTable, &QAction::triggered, this, &DocumentFiles::newTable);
  connect(a.open, &QAction::triggered, this, &DocumentFiles::openTableDialog);
  connect(a.save, &QAction::triggered, this, &DocumentFiles::save);
  connect(a.saveAs, &QAction::triggered, this, &DocumentFiles::saveAs);
  connect(a.metadata, &QAction::triggered, this, &DocumentFiles::editMetadata);
  connect(a.openFrames, &QAction::triggered, this, &DocumentFiles::openFramesDialog);
  connect(a.openFolder, &QAction::triggered, this, &DocumentFiles::openFolderDialog);
  connect(a.nextFrame, &QAction::triggered, frames_, &FrameLibrary::next);
  connect(a.previousFrame, &QAction::triggered, frames_, &FrameLibrary::previous);
  rebuildRecentMenu();
}

bool DocumentFiles::openTable(const QString& path) {
  ctab::ConversionReport report;
  ctab::LoadOptions options;
  options.report = &report;  // what reading it mended or skipped, for the Problems panel
  const ctab::Status status = document_->open(path, options);
  if (!status) {
    notifier_->error(QString::fromStdString(status.error().message));
    return false;
  }
  addRecentFile(path);
  QStringList warnings;
  for (const std::string& w : report.warnings) warnings << QString::fromStdString(w);
  emit tableWarnings(warnings);
  const QString removed = removeStaleTemporaries(path);
  notifier_->say(warnings.isEmpty() && removed.isEmpty()
                     ? tr("Opened %1").arg(path)
                     : !removed.isEmpty() ? tr("Opened %1; %2").arg(path, removed)
                                          : tr("Opened %1 with %n warning(s): see Problems", "",
                                               warnings.size())
                                                .arg(path));
  return true;
}

QString DocumentFiles::removeStaleTemporaries(const QString& path) {
  QStringList names;
  for (const std::string& f : ctab::removeStaleTemporaries(path.toStdString()))
    names << QFileInfo(QString::fromStdString(f)).fileName();
  if (names.isEmpty()) return {};
  return tr("removed %n temporary file(s) that an interrupted save left: %1", "", names.size())
      .arg(names.join(", "));
}

void DocumentFiles::openDropped(const QStringList& paths,
                                const std::function<void(const QString&)>& importTable) {
  QStringList frames;
  for (const QString& path : paths) {
    const auto format = ctab::formatFromPath(path.toStdString());
    if (format == ctab::TableFormat::Ctab) {
      if (maybeSave()) openTable(path);
    } else if (!QFileInfo(path).isDir() && format) {
      importTable(path);
    } else {
      frames << path;
    }
  }
  if (!frames.isEmpty()) openFrames(frames);
}

void DocumentFiles::openFrames(const QStringList& paths) {
  const int before = frames_->count();
  const int added = frames_->open(paths);
  if (added > 0) {
    // The frames just opened are the ones the user wants to see (issue 19: an added
    // frame went to the end of the strip and the old one stayed on screen).
    if (before > 0) frames_->setCurrentIndex(before);
    notifier_->say(tr("Opened %n frame(s)", "", added));
  }
  emit framesOpened();
}

QString DocumentFiles::startFolder() const {
  // File dialogs start where the document's table is, not in the working folder.
  return document_->path().isEmpty() ? QString() : QFileInfo(document_->path()).absolutePath();
}

void DocumentFiles::newTable() {
  if (maybeSave()) document_->reset();
}

void DocumentFiles::openTableDialog() {
  if (!maybeSave()) return;
  const QString path = QFileDialog::getOpenFileName(notifier_->window(), tr("Open table"),
                                                    startFolder(), tr(kOpenFilter));
  if (!path.isEmpty()) openTable(path);
}

void DocumentFiles::openFramesDialog() {
  const QString filter = tr("Camera frames (*.png *.jpg *.jpeg *.bmp *.yuyv *.yuv)");
  const QStringList paths =
      QFileDialog::getOpenFileNames(notifier_->window(), tr("Open frames"), startFolder(), filter);
  if (!paths.isEmpty()) openFrames(paths);
}

void DocumentFiles::openFolderDialog() {
  const QString dir = QFileDialog::getExistingDirectory(notifier_->window(),
                                                        tr("Open a folder of frames"), startFolder());
  if (!dir.isEmpty()) openFrames({dir});
}

bool DocumentFiles::save() {
  // A .cdt document back in free painting has cells no .cdt can hold: ask where.
  if (document_->path().isEmpty() || (isCdtPath(document_->path()) && !document_->isCdtMode()))
    return saveAs();
  if (document_->changedOnDisk()) {
    switch (askChangedOnDisk()) {
      case ChangedOnDiskAnswer::Overwrite:
        break;
      case ChangedOnDiskAnswer::SaveElsewhere:
        return saveAs();
      case ChangedOnDiskAnswer::Cancel:
        notifier_->say(tr("Not saved: %1 changed on disk").arg(document_->displayName()));
        return false;
    }
  }
  const auto saved = document_->saveAs(document_->path());
  if (!saved) {
    notifier_->error(QString::fromStdString(saved.error().message));
    return false;
  }
  const QString removed = removeStaleTemporaries(document_->path());
  notifier_->say(removed.isEmpty() ? tr("Saved %1").arg(document_->path())
                                   : tr("Saved %1; %2").arg(document_->path(), removed));
  return true;
}

bool DocumentFiles::saveAs() {
  // In CDT mode the rectangles are the document (.cdt); a .ctab keeps their cells. A
  // set's tables go to a .ctab, whatever mode one of them is in: a .cdt holds one.
  const bool cdt = document_->isCdtMode() && document_->tableCount() == 1;
  QString suggested = document_->path();
  if (!cdt && isCdtPath(suggested))
    suggested =
        QFileInfo(suggested).path() + "/" + QFileInfo(suggested).completeBaseName() + ".ctab";
  const QString filter = cdt ? tr(kCdtFilter) + ";;" + tr(kTableFilter) : tr(kTableFilter);
  QString path =
      QFileDialog::getSaveFileName(notifier_->window(), tr("Save table"), suggested, filter);
  if (path.isEmpty()) return false;
  if (QFileInfo(path).suffix().isEmpty()) path += cdt ? ".cdt" : ".ctab";
  const auto saved = document_->saveAs(path);
  if (!saved) {
    notifier_->error(QString::fromStdString(saved.error().message));
    return false;
  }
  addRecentFile(path);
  return true;
}

DocumentFiles::ChangedOnDiskAnswer DocumentFiles::askChangedOnDisk() {
  QMessageBox box(QMessageBox::Warning, tr("File changed on disk"),
                  tr("%1 was changed on disk since you opened or saved it, by another editor "
                     "or program.\nSaving now replaces those changes with yours.")
                      .arg(document_->path()),
                  QMessageBox::NoButton, notifier_->window());
  box.setObjectName("changedOnDiskBox");
  QPushButton* overwrite = box.addButton(tr("Overwrite"), QMessageBox::DestructiveRole);
  overwrite->setObjectName("overwriteButton");
  QPushButton* elsewhere = box.addButton(tr("Save As..."), QMessageBox::AcceptRole);
  elsewhere->setObjectName("saveElsewhereButton");
  QPushButton* cancel = box.addButton(QMessageBox::Cancel);
  cancel->setObjectName("cancelButton");
  box.setDefaultButton(cancel);  // a hurried Enter keeps the other's work
  box.exec();
  if (box.clickedButton() == overwrite) return ChangedOnDiskAnswer::Overwrite;
  if (box.clickedButton() == elsewhere) return ChangedOnDiskAnswer::SaveElsewhere;
  return ChangedOnDiskAnswer::Cancel;
}

bool DocumentFiles::maybeSave() {
  if (!document_->isModified()) return true;
  QMessageBox box(QMessageBox::Question, tr("Unsaved changes"),
                  tr("%1 has unsaved changes. Save them?").arg(document_->displayName()),
                  QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel,
                  notifier_->window());
  box.setObjectName("unsavedBox");
  box.setDefaultButton(QMessageBox::Save);
  switch (box.exec()) {
    case QMessageBox::Save:
      return save();
    case QMessageBox::Discard:
      return true;
    default:
      return false;
  }
}

void DocumentFiles::editMetadata() {
  MetadataDialog dialog(document_->metadata(), notifier_->window());
  if (dialog.exec() == QDialog::Accepted) document_->setMetadata(dialog.metadata());
}

void DocumentFiles::addRecentFile(const QString& path) {
  QSettings s;
  QStringList recent = s.value("recentFiles").toStringList();
  const QString absolute = QFileInfo(path).absoluteFilePath();
  recent.removeAll(absolute);
  recent.prepend(absolute);
  while (recent.size() > kRecentFiles)
    recent.removeLast();
  s.setValue("recentFiles", recent);
  rebuildRecentMenu();
}

void DocumentFiles::rebuildRecentMenu() {
  if (!recentMenu_) return;
  recentMenu_->clear();
  const QStringList recent = QSettings().value("recentFiles").toStringList();
  for (const QString& path : recent) {
    QAction* act = recentMenu_->addAction(QFileInfo(path).fileName());
    act->setToolTip(path);
    connect(act, &QAction::triggered, this, [this, path] {
      if (maybeSave()) openTable(path);
    });
  }
  recentMenu_->setEnabled(!recent.isEmpty());
}

std::optional<RawFrameFormat> DocumentFiles::askRawFormat(const QString& folder,
                                                          const QString& sample) {
  if (fixedRawFormat_) return fixedRawFormat_;
  // Remembered per folder: a team's log folder is asked about once, ever.
  QSettings s;
  const QString key = "rawFormats/" + QString(folder).replace('/', '|');
  if (s.contains(key + "/format")) {
    if (auto known = parseRawFrameFormat(s.value(key + "/format").toString(),
                                         s.value(key + "/size").toString()))
      return known;
  }
  RawFormatDialog dialog(folder, guessRawFormat(QFileInfo(sample).size()), notifier_->window());
  if (dialog.exec() != QDialog::Accepted) return std::nullopt;
  const RawFrameFormat f = dialog.format();
  s.setValue(key + "/format", rawFormatName(f.format));
  s.setValue(key + "/size", QString("%1x%2").arg(f.width).arg(f.height));
  return f;
}

void DocumentFiles::offerRecovery() {
  for (const RecoveryCandidate& c : Autosave::pending()) {
    QString original;
    auto doc = Autosave::load(c.file, &original);
    if (!doc) {
      QMessageBox box(QMessageBox::Warning, tr("Damaged recovery file"),
                      tr("The recovery file %1 cannot be read and is kept as it is:\n%2")
                          .arg(c.file, QString::fromStdString(doc.error().message)),
                      QMessageBox::Ok, notifier_->window());
      box.setObjectName("recoveryDamagedBox");
      box.exec();
      continue;
    }
    const QString name = original.isEmpty() ? tr("an untitled table") : original;
    QMessageBox box(QMessageBox::Question, tr("Recover unsaved work"),
                    tr("Colortable Studio did not close properly. Unsaved work on %1 was kept "
                       "(%2). Recover it?")
                        .arg(name, QLocale().toString(c.saved, QLocale::ShortFormat)),
                    QMessageBox::NoButton, notifier_->window());
    box.setObjectName("recoveryBox");
    QPushButton* recover = box.addButton(tr("Recover"), QMessageBox::AcceptRole);
    QPushButton* discard = box.addButton(tr("Discard"), QMessageBox::DestructiveRole);
    box.addButton(tr("Later"), QMessageBox::RejectRole);
    recover->setObjectName("recoverButton");
    discard->setObjectName("discardButton");
    box.setDefaultButton(recover);
    box.exec();
    if (box.clickedButton() == recover) {
      if (!maybeSave()) return;
      document_->recover(doc.value(), original);
      QFile::remove(c.file);
      autosave_->saveNow();  // under this session's name, at once
      notifier_->say(tr("Recovered %1").arg(name), 6000);
      return;  // one document at a time; the others are offered next start
    }
    if (box.clickedButton() == discard) QFile::remove(c.file);
  }
}

}  // namespace studio
