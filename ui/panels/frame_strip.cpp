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
  connect(this, &QListWidget::currentRowChanged, frames_, &FrameLibrary::setCurrentIndex);
}

void FrameStrip::rebuild() {
  const QSignalBlocker block(this);
  clear();
  for (int i = 0; i < frames_->count(); ++i) {
    const Frame& f = frames_->at(i);
    auto* item = new QListWidgetItem(QIcon(QPixmap::fromImage(f.thumbnail)), QFileInfo(f.path).fileName());
    item->setToolTip(f.path);
    addItem(item);
  }
  setCurrentRow(frames_->currentIndex());
}

}  // namespace studio
