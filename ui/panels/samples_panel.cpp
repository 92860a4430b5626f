#include "panels/samples_panel.h"

#include <algorithm>

#include <QFileInfo>
#include <QKeyEvent>
#include <QListWidget>
#include <QPushButton>
#include <QVBoxLayout>

#include "document/editor_document.h"
#include "document/frame_library.h"
#include "render/class_overlay.h"

namespace studio {

SamplesPanel::SamplesPanel(EditorDocument* document, FrameLibrary* frames, QWidget* parent)
    : QWidget(parent),
      document_(document),
      frames_(frames),
      list_(new QListWidget(this)),
      remove_(new QPushButton(tr("Remove Click"), this)) {
  list_->setObjectName("samplesList");
  list_->setToolTip(
      tr("The calibrate mode's clicks; Delete removes one, a double-click shows its frame"));
  remove_->setObjectName("removeSample");
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(list_);
  layout->addWidget(remove_, 0, Qt::AlignLeft);
  connect(remove_, &QPushButton::clicked, this, &SamplesPanel::removeSelected);
  connect(document_, &EditorDocument::clicksChanged, this, &SamplesPanel::refresh);
  connect(document_, &EditorDocument::classesChanged, this, &SamplesPanel::refresh);
  connect(list_, &QListWidget::itemDoubleClicked, this, [this](QListWidgetItem* item) {
    const auto& clicks = document_->clicks();
    const std::size_t i = item->data(Qt::UserRole).toULongLong();
    if (i >= clicks.size()) return;
    for (int f = 0; f < frames_->count(); ++f)
      if (frames_->at(f).path.toStdString() == clicks[i].frame) frames_->setCurrentIndex(f);
  });
  refresh();
}

void SamplesPanel::refresh() {
  list_->clear();
  const auto& clicks = document_->clicks();
  std::vector<std::size_t> order(clicks.size());
  for (std::size_t i = 0; i < order.size(); ++i)
    order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return clicks[a].classBit < clicks[b].classBit;
  });
  const ctab::ClassSet& classes = document_->classes();
  for (std::size_t i : order) {
    const ctab::CalibrationClick& c = clicks[i];
    const bool none = c.classBit < 0 || c.classBit >= classes.size();
    auto* item = new QListWidgetItem(
        tr("%1 \u2014 %2 (%3, %4), %n pixel(s)", "", int(c.colours.size()))
            .arg(none ? tr("none") : QString::fromStdString(classes.at(c.classBit).name))
            .arg(QFileInfo(QString::fromStdString(c.frame)).fileName())
            .arg(int(c.x))
            .arg(int(c.y)),
        list_);
    if (!none)
      item->setIcon(
          QPixmap::fromImage(classSwatch(ctab::ClassBits(1u << c.classBit), classes, 12)));
    item->setData(Qt::UserRole, qulonglong(i));
  }
  remove_->setEnabled(!clicks.empty());
}

void SamplesPanel::removeSelected() {
  QListWidgetItem* item = list_->currentItem();
  if (!item) return;
  document_->removeClick(item->data(Qt::UserRole).toULongLong());
}

void SamplesPanel::keyPressEvent(QKeyEvent* event) {
  if (event->key() == Qt::Key_Delete || event->key() == Qt::Key_Backspace) {
    removeSelected();
    return;
  }
  QWidget::keyPressEvent(event);
}

}  // namespace studio
