#include "panels/frame_strip.h"

#include <QFileInfo>

#include "document/frame_library.h"

namespace studio {

FrameStrip::FrameStrip(FrameLibrary* frames, QWidget* parent) : QListWidget(parent), frames_(frames) {
  setObjectName("frameStrip");
  setViewMode(QListView::IconMode);
  setFlow(QListView::LeftToRight);
  setWrapping(false);
  setIconSize(QSize(96, 72));
  setMovement(QListView::Static);
  setUniformItemSizes(true);
  setMinimumHeight(100);
  setMaximumHeight(150);  // a strip, not a gallery: the frame itself gets the room
  setToolTip(tr("Open frames; PageUp / PageDown step through them"));
  connect(frames_, &FrameLibrary::framesChanged, this, &FrameStrip::rebuild);
  connect(frames_, &FrameLibrary::currentChanged, this, [this](int index) {
    const QSignalBlocker block(this);
    setCurrentRow(index);
    if (index >= 0) scrollToItem(item(index));
  });
  connect(frames_, &FrameLibrary::liveThumbnailChanged, this, [this] {
    if (const Frame* live = frames_->liveFrame())
      if (QListWidgetItem* first = item(0)) first->setIcon(QIcon(QPixmap::fromImage(live->thumbnail)));
  });
  connect(this, &QListWidget::currentRowChanged, frames_, &FrameLibrary::setCurrentIndex);
}

void FrameStrip::rebuild() {
  const QSignalBlocker block(this);
  clear();
  for (int i = 0; i < frames_->count(); ++i) {
    const Frame& f = frames_->at(i);
    const QString name = f.live() ? tr("\u25cf Live") : QFileInfo(f.path).fileName();
    auto* item = new QListWidgetItem(QIcon(QPixmap::fromImage(f.thumbnail)), name);
    item->setToolTip(f.live() ? tr("The live source: %1").arg(f.path) : f.path);
    addItem(item);
  }
  setCurrentRow(frames_->currentIndex());
}

}  // namespace studio
