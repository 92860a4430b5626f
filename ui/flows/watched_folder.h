// A folder that fills while the editor looks at it (a robot's logs copied in as they
// are recorded): the core's FolderWatch is polled a few times a second and each frame
// that has become whole joins the frame set, once. While the newest frame is shown,
// the view follows the newest; a user looking at an older one is left there.
#pragma once

#include <memory>

#include <QObject>
#include <QTimer>

namespace ctab {
class FolderWatch;
}

namespace studio {

class FrameLibrary;

class WatchedFolder : public QObject {
  Q_OBJECT
 public:
  static constexpr int kPollMs = 250;

  /// Opens the frames already in the folder and starts watching it.
  WatchedFolder(const QString& folder, FrameLibrary* frames, QObject* parent = nullptr);
  ~WatchedFolder() override;

  /// Polls now (tests drive the clock through it; the timer calls it too).
  void poll();
  const QString& folder() const { return folder_; }
  int arrived() const { return arrived_; }

 signals:
  /// Frames joined the set (how many this time).
  void framesArrived(int count);
  /// The folder cannot be watched any more (removed, unreadable): one line.
  void failed(const QString& why);

 private:
  QString folder_;
  FrameLibrary* frames_;
  std::unique_ptr<ctab::FolderWatch> watch_;
  QTimer timer_;
  int arrived_ = 0;
};

}  // namespace studio
