// Watches the document's file while it is open: when another editor or program writes
// it, the user is offered to reload it at once (not only told at Save). With unsaved
// work they choose: reload and discard it, reload and keep it as a table of the set
// (one per table with edits, named after it), or ignore the change (Save still asks).
// The document's own saves change its stamp and ask nothing. The question waits until
// no other dialog is open.
#pragma once

#include <QObject>
#include <QString>

#include "ctab/file_io.h"

class QFileSystemWatcher;
class QTimer;

namespace studio {

class EditorDocument;
class Notifier;

class FileWatch : public QObject {
  Q_OBJECT
 public:
  FileWatch(EditorDocument* document, Notifier* notifier, QObject* parent = nullptr);

  enum class Answer { Reload, ReloadKeepingWork, Ignore };
  /// Reloads the file as `answer` says (what the question's buttons do).
  void apply(Answer answer);
  /// Off: changes are not asked about (Save still asks).
  void setEnabled(bool on) { enabled_ = on; }

 signals:
  /// The file was read again (the load's own warnings go where an open's go).
  void reloaded();

 private:
  void watchPath();
  void onChanged();
  void check();
  Answer ask() const;

  EditorDocument* document_;
  Notifier* notifier_;
  QFileSystemWatcher* watcher_;
  QTimer* settle_;  // a writer's temporary and rename arrive as several events
  ctab::FileStamp lastAsked_;
  bool asking_ = false;
  bool enabled_ = true;
};

}  // namespace studio
