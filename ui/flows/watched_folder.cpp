#include "flows/watched_folder.h"

#include <QStringList>

#include "ctab/live/folder_watch.h"
#include "document/frame_library.h"

namespace studio {

WatchedFolder::WatchedFolder(const QString& folder, FrameLibrary* frames, QObject* parent)
    : QObject(parent),
      folder_(folder),
      frames_(frames),
      watch_(std::make_unique<ctab::FolderWatch>(folder.toStdString(), [](const std::string& name) {
        return FrameLibrary::isFrameFile(QString::fromStdString(name));
      })) {
  timer_.setInterval(kPollMs);
  connect(&timer_, &QTimer::timeout, this, &WatchedFolder::poll);
  timer_.start();
}

WatchedFolder::~WatchedFolder() = default;

void WatchedFolder::poll() {
  auto ready = watch_->poll();
  if (!ready) {
    timer_.stop();
    emit failed(QString::fromStdString(ready.error().message));
    return;
  }
  if (ready->empty()) return;
  QStringList paths;
  for (const std::string& path : ready.value())
    paths << QString::fromStdString(path);
  const bool following = frames_->currentIndex() < 0 || frames_->currentIndex() == frames_->count() - 1;
  const int added = frames_->open(paths);
  if (added <= 0) return;
  arrived_ += added;
  if (following) frames_->setCurrentIndex(frames_->count() - 1);
  emit framesArrived(added);
}

}  // namespace studio
