#include "flows/file_watch.h"

#include <QApplication>
#include <QFileInfo>
#include <QFileSystemWatcher>
#include <QMainWindow>
#include <QMessageBox>
#include <QPushButton>
#include <QScopedValueRollback>
#include <QTimer>

#include "document/editor_document.h"
#include "flows/notifier.h"

namespace studio {

FileWatch::FileWatch(EditorDocument* document, Notifier* notifier, QObject* parent)
    : QObject(parent),
      document_(document),
      notifier_(notifier),
      watcher_(new QFileSystemWatcher(this)),
      settle_(new QTimer(this)) {
  settle_->setSingleShot(true);
  settle_->setInterval(300);
  connect(settle_, &QTimer::timeout, this, &FileWatch::check);
  connect(watcher_, &QFileSystemWatcher::fileChanged, this, &FileWatch::onChanged);
  // An atomic save renames a new file over the old: the folder says so when the file
  // itself (the old inode) is no longer watched.
  connect(watcher_, &QFileSystemWatcher::directoryChanged, this, &FileWatch::onChanged);
  connect(document_, &EditorDocument::pathChanged, this, &FileWatch::watchPath);
  connect(document_, &EditorDocument::documentReset, this, &FileWatch::watchPath);
  watchPath();
}

void FileWatch::watchPath() {
  if (!watcher_->files().isEmpty()) watcher_->removePaths(watcher_->files());
  if (!watcher_->directories().isEmpty()) watcher_->removePaths(watcher_->directories());
  const QString path = document_->path();
  lastAsked_ = {};
  if (path.isEmpty()) return;
  watcher_->addPath(QFileInfo(path).absolutePath());
  if (QFileInfo::exists(path)) watcher_->addPath(path);
}

void FileWatch::onChanged() {
  const QString path = document_->path();
  if (!path.isEmpty() && QFileInfo::exists(path) && !watcher_->files().contains(path))
    watcher_->addPath(path);  // the renamed-over file is a new one to watch
  settle_->start();
}

void FileWatch::check() {
  if (asking_ || !document_->changedOnDisk()) return;
  if (!enabled_) return;
  // Never over another question: a box that came up over a dialog would be answered
  // blind; it is asked once that dialog is closed.
  if (QApplication::activeModalWidget()) {
    settle_->start(500);
    return;
  }
  const ctab::FileStamp now = ctab::stampFile(document_->path().toStdString());
  if (now == lastAsked_) return;  // ignored once: asked again only after another write
  lastAsked_ = now;
  const QScopedValueRollback<bool> guard(asking_, true);
  apply(ask());
}

FileWatch::Answer FileWatch::ask() const {
  const bool work = document_->isModified();
  QMessageBox box(QMessageBox::Question, tr("File changed on disk"),
                  work ? tr("%1 was changed on disk by another editor or program, and you have "
                            "unsaved changes.\nReload the file?")
                             .arg(document_->path())
                       : tr("%1 was changed on disk by another editor or program.\nReload it?")
                             .arg(document_->path()),
                  QMessageBox::NoButton, notifier_->window());
  box.setObjectName("fileChangedBox");
  QPushButton* keep = nullptr;
  if (work) {
    keep = box.addButton(tr("Reload, Keep My Work as a Table"), QMessageBox::AcceptRole);
    keep->setObjectName("reloadKeepButton");
  }
  QPushButton* reload =
      box.addButton(work ? tr("Reload, Discard My Changes") : tr("Reload"),
                    work ? QMessageBox::DestructiveRole : QMessageBox::AcceptRole);
  reload->setObjectName("reloadButton");
  QPushButton* ignore = box.addButton(tr("Ignore"), QMessageBox::RejectRole);
  ignore->setObjectName("ignoreButton");
  box.setDefaultButton(keep ? keep : reload);
  box.setEscapeButton(ignore);
  box.exec();
  if (box.clickedButton() == keep && keep) return Answer::ReloadKeepingWork;
  if (box.clickedButton() == reload) return Answer::Reload;
  return Answer::Ignore;
}

void FileWatch::apply(Answer answer) {
  if (answer == Answer::Ignore) {
    notifier_->say(tr("%1 changed on disk; Save will ask before overwriting it")
                       .arg(document_->displayName()),
                   8000);
    return;
  }
  // The work to keep: each table with edits, as the user sees it now.
  std::vector<std::pair<QString, ctab::TableDocument>> kept;
  if (answer == Answer::ReloadKeepingWork)
    for (int i = 0; i < document_->tableCount(); ++i)
      if (document_->isTableModified(i))
        kept.emplace_back(document_->tableName(i), document_->tableContent(i));
  const QString path = document_->path();
  if (const ctab::Status opened = document_->open(path); !opened) {
    notifier_->error(QString::fromStdString(opened.error().message));
    return;
  }
  QStringList names;
  for (const auto& [name, content] : kept) {
    // A name beside the file's tables: "mine", "top_mine", then numbered.
    const QString base = name.isEmpty() ? QStringLiteral("mine") : name + QStringLiteral("_mine");
    QString unique = base;
    for (int n = 2; !document_->checkTableName(unique, -1); ++n) unique = base + QString::number(n);
    if (const ctab::Status added = document_->addTable(unique, false); !added) {
      notifier_->error(QString::fromStdString(added.error().message));
      continue;
    }
    if (const ctab::Status in = document_->importDocument(content, unique); !in) {
      notifier_->error(QString::fromStdString(in.error().message));
      continue;
    }
    names << unique;
  }
  emit reloaded();
  notifier_->say(names.isEmpty()
                     ? tr("Reloaded %1 as it is on disk").arg(path)
                     : tr("Reloaded %1; your unsaved work is the table %2").arg(path, names.join(", ")),
                 8000);
}

}  // namespace studio
