// Autosave and crash recovery. The document, every table of it, is written to a recovery file (a
// .ctab in the platform's application-data folder, named after the document, with the core's atomic
// save) 30 s after the first unsaved change and after every edit that changes more than 10,000
// cells; a clean save or close deletes it. On the next start, recovery files newer than their
// documents are offered back.
#pragma once

#include <vector>

#include <QDateTime>
#include <QObject>
#include <QString>
#include <QTimer>

#include "ctab/table_document.h"

namespace studio {

class EditorDocument;

/// A recovery file found at start-up.
struct RecoveryCandidate {
  QString file;      ///< the recovery file
  QString original;  ///< the document it recovers ("" for one never saved)
  QDateTime saved;   ///< when it was written
};

class Autosave : public QObject {
  Q_OBJECT
 public:
  static constexpr int kDelayMs = 30000;
  static constexpr int kLargeEditCells = 10000;
  /// Metadata keys a recovery file carries besides the document's own.
  static constexpr const char* kRecoveryOfKey = "recovery_of";

  explicit Autosave(EditorDocument* document, QObject* parent = nullptr);

  /// The delay after the first unsaved change (tests shorten it).
  void setDelay(int ms) { timer_.setInterval(ms); }
  /// The folder of recovery files: the application-data folder's recovery/.
  static QString recoveryDir();
  /// The recovery file the current document writes to.
  QString recoveryPath() const;
  /// Writes the recovery file now (when there is unsaved work).
  bool saveNow();
  /// Deletes the current recovery file (a clean save, a discarding close).
  void discard();
  int saves() const { return saves_; }

  /// Recovery files newer than their documents (or of documents never saved).
  static std::vector<RecoveryCandidate> pending();
  /// A recovery file's tables, without the recovery keys; an error names the file.
  static ctab::Result<ctab::TableSet> load(const QString& file, QString* original = nullptr);

 signals:
  void saved(const QString& path);
  void failed(const QString& message);

 private:
  EditorDocument* document_;
  QTimer timer_;
  QString written_;  ///< the recovery file last written, deleted when it is stale
  int saves_ = 0;
};

}  // namespace studio
