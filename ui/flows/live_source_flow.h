// A live source in the editor (issue 23): a video file, a network stream or a camera
// played into the frame set's live frame, or a folder whose frames join the set as
// they arrive. The core's LiveCapture reads on its own thread; this flow takes its
// newest frame only once the preview has segmented the one before, so a slow display
// drops frames, never queues them, and strokes are never dropped for frames.
// Freezing holds the frame (paint on it, step through the recorder's history); Keep
// Frame and Record write lossless PNGs into a folder remembered per document.
#pragma once

#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <QObject>
#include <QString>
#include <QTimer>

#include "ctab/live/captured_frame.h"
#include "ctab/live/rate_meter.h"
#include "ctab/live/source_spec.h"
#include "ctab/live/video_reader.h"
#include "flows/thread_wake.h"

namespace ctab {
class FrameRecorder;
class LiveCapture;
}  // namespace ctab

namespace studio {

class EditorActions;
class EditorDocument;
class FrameLibrary;
class Notifier;
class SegmentationPreview;
class WatchedFolder;

class LiveSourceFlow : public QObject {
  Q_OBJECT
 public:
  enum class State {
    Idle,     ///< no source
    Opening,  ///< a stream or camera is being opened (off the window's thread)
    Playing,
    Stopped,  ///< it ended or failed: the last frame stays, Reconnect opens it again
  };
  static constexpr int kDefaultHistoryFrames = 250;

  LiveSourceFlow(EditorDocument* document, FrameLibrary* frames, SegmentationPreview* preview,
                 Notifier* notifier, QObject* parent = nullptr);
  ~LiveSourceFlow() override;

  void bindActions(EditorActions& actions);

  /// Opens what `text` names (a URL, /dev/videoN, a folder or a video file); the
  /// source before is closed first. The outcome comes as stateChanged().
  void open(const QString& text);
  void openDialog();
  void reconnect();
  /// Closes the source and takes its live frame out of the set.
  void stop();
  void setLooping(bool loop);

  void setFrozen(bool frozen);
  /// While frozen: the frame `delta` places later (negative: earlier) in the history.
  void step(int delta);
  /// The shown frame as a PNG in the keep folder, opened in the frame set.
  bool keepFrame();
  bool setRecording(bool on);
  /// How many frames the recorder's history keeps (a setting, remembered).
  void setHistoryFrames(int frames);
  int historyFrames() const { return historyFrames_; }
  /// Where kept and recorded frames go, remembered per document.
  void setKeepFolder(const QString& folder);
  QString keepFolder() const;
  bool chooseKeepFolder();

  State state() const { return state_; }
  bool frozen() const { return frozen_; }
  bool recording() const { return recorder_ != nullptr; }
  bool watchingFolder() const { return folder_ != nullptr; }
  const QString& sourceText() const { return text_; }
  /// "stream http://...", "camera /dev/video0 640x480 at 30 fps", ...
  QString description() const;
  /// Why it stopped or could not open, one line; empty while it plays.
  const QString& stoppedWhy() const { return why_; }
  /// Whether it stopped by failing (a stream that dropped), not by ending (a video).
  bool failed() const { return failed_; }
  const ctab::SourceInfo* info() const;
  bool lossy() const;
  double captureRate() const;
  double displayRate() const;
  std::uint64_t captured() const;
  /// Frames the display never showed (the newest won).
  std::uint64_t dropped() const;
  int historySize() const;
  std::size_t historyBytes() const;
  /// While frozen, the shown frame's place in the history and its length.
  int historyPosition() const { return frozen_ ? position_ : -1; }
  int historyLength() const { return static_cast<int>(history_.size()); }
  /// The frame the live frame shows (null before the first).
  const ctab::FramePtr& shownFrame() const { return shown_; }

 signals:
  void stateChanged();
  /// Twice a second while a source is open: rates, counts, memory.
  void statsChanged();
  /// A new frame went into the live frame.
  void frameShown();

 private:
  struct OpenJob;
  /// What the capture thread says, for the window to read when woken.
  struct Mailbox {
    struct Stopped {
      std::uint64_t generation;
      std::string why;
      bool failed;
    };
    std::mutex mutex;
    std::optional<Stopped> stopped;
  };
  void onWoken();
  void beginOpen(const ctab::SourceSpec& spec);
  void finishOpen();
  void onStopped(const QString& why, bool failed);
  void pump();
  void show(ctab::FramePtr frame);
  void onPreviewUpdated();
  void setState(State state);
  void closeSource();
  void fail(const QString& why);
  void rememberRecent(const QString& text);
  QString keepFolderKey() const;

  EditorDocument* document_;
  FrameLibrary* frames_;
  SegmentationPreview* preview_;
  Notifier* notifier_;
  EditorActions* actions_ = nullptr;

  State state_ = State::Idle;
  QString text_, why_;
  bool loop_ = false, frozen_ = false, failed_ = false;
  int historyFrames_ = kDefaultHistoryFrames;
  std::unique_ptr<ctab::LiveCapture> capture_;
  std::unique_ptr<WatchedFolder> folder_;
  std::shared_ptr<OpenJob> opening_;
  QTimer openPoll_, statsTimer_;
  std::shared_ptr<ctab::FrameRecorder> recorder_;
  ctab::FramePtr shown_;
  std::uint64_t lastDisplayed_ = ~std::uint64_t{0};
  ctab::RateMeter displayMeter_;
  std::vector<ctab::FramePtr> history_;  ///< while frozen: the history as it was
  int position_ = -1;
  ctab::SourceKind kind_ = ctab::SourceKind::File;
  std::uint64_t generation_ = 0;  ///< which capture a message came from
  ThreadWake wake_;
  std::shared_ptr<Mailbox> mailbox_ = std::make_shared<Mailbox>();
};

}  // namespace studio
