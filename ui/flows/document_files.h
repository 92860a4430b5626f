// The document's files and the questions they ask: new, open, save and save as (a
// .cdt only for one table in CDT mode), unsaved work before it is lost, the recent
// files, the metadata, frames and folders of frames (a raw folder's layout asked once
// and remembered), and the recovery of an editor that crashed.
#pragma once

#include <functional>

#include <optional>

#include <QObject>
#include <QStringList>

#include "document/frame_library.h"

class QMenu;

namespace studio {

class Autosave;
class EditorActions;
class EditorDocument;
class Notifier;

class DocumentFiles : public QObject {
  Q_OBJECT
 public:
  DocumentFiles(EditorDocument* document, FrameLibrary* frames, Autosave* autosave,
                Notifier* notifier, QObject* parent = nullptr);

  /// Links the File menu's actions; the recent files fill `recentMenu`.
  void bindActions(const EditorActions& actions, QMenu* recentMenu);

  /// Opens a table as the document; shows the error and keeps the document on failure.
  bool openTable(const QString& path);
  /// Opens frames and folders and shows the first new one; unreadable files go to the
  /// problems panel.
  void openFrames(const QStringList& paths);
  /// What a drop brings: a .ctab opens as the document (after asking about unsaved
  /// work), another table format goes to `importTable`, the rest are frames and folders.
  void openDropped(const QStringList& paths, const std::function<void(const QString&)>& importTable);
  /// Saves to the document's file; if another editor wrote it since it was opened or
  /// saved, asks first (overwrite, save elsewhere, cancel). A failed save is reported
  /// and the document stays unsaved.
  bool save();
  bool saveAs();
  /// Asks to save, discard or cancel when there is unsaved work; true to go on.
  bool maybeSave();
  /// Offers back the work of an editor that crashed: each recovery file newer than
  /// its document (recover, discard or later); a damaged one is reported and kept.
  void offerRecovery();
  /// Raw frames of every folder in this layout, without asking (the command line's --raw).
  void setFixedRawFormat(std::optional<RawFrameFormat> format) { fixedRawFormat_ = format; }
  /// Where file dialogs start: the document's folder ("" without a file).
  QString startFolder() const;

 signals:
  /// Frames were opened (the table set remembers them for the current table).
  void framesOpened();
  /// What reading the opened table mended or skipped (empty: nothing), one line each.
  void tableWarnings(const QStringList& lines);

 private:
  enum class ChangedOnDiskAnswer { Overwrite, SaveElsewhere, Cancel };
  ChangedOnDiskAnswer askChangedOnDisk();
  void newTable();
  void openTableDialog();
  void openFramesDialog();
  void openFolderDialog();
  void editMetadata();
  void addRecentFile(const QString& path);
  /// Removes the temporaries that killed saves of `path` left; "" or what was said.
  QString removeStaleTemporaries(const QString& path);
  void rebuildRecentMenu();
  std::optional<RawFrameFormat> askRawFormat(const QString& folder, const QString& sample);

  EditorDocument* document_;
  FrameLibrary* frames_;
  Autosave* autosave_;
  Notifier* notifier_;
  QMenu* recentMenu_ = nullptr;
  std::optional<RawFrameFormat> fixedRawFormat_;
};

}  // namespace studio
