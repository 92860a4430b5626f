#include "document/autosave.h"

#include <QCoreApplication>
#include <QCryptographicHash>
#include <QDir>
#include <QFileInfo>
#include <QStandardPaths>

#include "ctab/table_io.h"

#include "document/editor_document.h"

namespace studio {

Autosave::Autosave(EditorDocument* document, QObject* parent)
    : QObject(parent), document_(document) {
  timer_.setSingleShot(true);
  timer_.setInterval(kDelayMs);
  connect(&timer_, &QTimer::timeout, this, &Autosave::saveNow);
  connect(document_, &EditorDocument::modifiedChanged, this, [this](bool modified) {
    if (!modified) {
      timer_.stop();
      discard();  // saved (or undone back to the saved state): nothing to recover
    } else if (!timer_.isActive()) {
      timer_.start();
    }
  });
  connect(document_, &EditorDocument::cellsChanged, this, [this](int cells) {
    if (cells > kLargeEditCells) saveNow();  // a big edit is not left to chance
  });
  connect(document_, &EditorDocument::pathChanged, this, [this] {
    // The recovery file is named after the document: a new name leaves the old stale.
    if (!written_.isEmpty() && written_ != recoveryPath()) discard();
  });
}

QString Autosave::recoveryDir() {
  return QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation))
      .filePath("recovery");
}

QString Autosave::recoveryPath() const {
  const QString path = document_->path();
  QString name;
  if (path.isEmpty()) {
    name = QString("untitled-%1").arg(QCoreApplication::applicationPid());
  } else {
    // The name for people, a hash of the whole path so that two default.ctab differ.
    const QByteArray hash =
        QCryptographicHash::hash(path.toUtf8(), QCryptographicHash::Sha1).toHex().left(8);
    name = QFileInfo(path).completeBaseName() + "-" + QString::fromLatin1(hash);
  }
  return QDir(recoveryDir()).filePath(name + ".ctab");
}

bool Autosave::saveNow() {
  timer_.stop();
  if (!document_->isModified()) return false;
  const QString path = recoveryPath();
  if (!QDir().mkpath(recoveryDir())) {
    emit failed(tr("%1: cannot create the recovery folder").arg(recoveryDir()));
    return false;
  }
  ctab::TableSet copy = document_->contentSet();
  copy.metadata[kRecoveryOfKey] = document_->path().toStdString();
  auto result = ctab::saveTableSet(path.toStdString(), copy);  // the core's atomic save
  if (!result) {
    emit failed(QString::fromStdString(result.error().message));
    return false;
  }
  if (!written_.isEmpty() && written_ != path) QFile::remove(written_);
  written_ = path;
  ++saves_;
  emit saved(path);
  return true;
}

void Autosave::discard() {
  if (!written_.isEmpty()) QFile::remove(written_);
  written_.clear();
}

ctab::Result<ctab::TableSet> Autosave::load(const QString& file, QString* original) {
  auto set = ctab::loadTableSet(file.toStdString());
  if (!set) return set.error();
  auto it = set->metadata.find(kRecoveryOfKey);
  if (original)
    *original = it != set->metadata.end() ? QString::fromStdString(it->second) : QString();
  if (it != set->metadata.end()) set->metadata.erase(it);
  return set;
}

std::vector<RecoveryCandidate> Autosave::pending() {
  std::vector<RecoveryCandidate> found;
  const QDir dir(recoveryDir());
  for (const QFileInfo& info : dir.entryInfoList({"*.ctab"}, QDir::Files, QDir::Time)) {
    RecoveryCandidate c{info.absoluteFilePath(), QString(), info.lastModified()};
    QString original;
    if (load(c.file, &original)) {
      c.original = original;
      // Only work newer than the document: after a save the file would be gone.
      const QFileInfo doc(original);
      if (!original.isEmpty() && doc.exists() && doc.lastModified() > info.lastModified()) continue;
    }
    found.push_back(c);  // damaged ones too: the offer reports them
  }
  return found;
}

}  // namespace studio
