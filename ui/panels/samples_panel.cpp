#include "panels/samples_panel.h"

#include <QComboBox>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QVBoxLayout>

#include "ctab/autocalibration.h"
#include "ctab/click_samples.h"

#include "document/editor_document.h"
#include "document/frame_library.h"
#include "render/class_overlay.h"

namespace studio {
namespace {
constexpr int kAllClasses = -2;  // the filter's first entry
}

SamplesPanel::SamplesPanel(EditorDocument* document, FrameLibrary* frames, QWidget* parent)
    : QWidget(parent),
      document_(document),
      frames_(frames),
      shown_(new QLabel(this)),
      filter_(new QComboBox(this)),
      list_(new QListWidget(this)),
      remove_(new QPushButton(tr("Remove Click"), this)) {
  shown_->setObjectName("samplesShownFrame");
  filter_->setObjectName("samplesFilter");
  filter_->setToolTip(tr("Show the clicks of one class only"));
  list_->setObjectName("samplesList");
  list_->setToolTip(
      tr("The calibrate mode's clicks, newest first; Delete removes one, a double-click shows "
         "its frame"));
  remove_->setObjectName("removeSample");
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  // One row of controls above the list, so that the list has the dock's height.
  // Narrow, so that the bottom tab group's minimum width does not squeeze the image:
  // the frame's name gives way first (its tooltip keeps it whole), the filter shows at
  // least a class name.
  shown_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  filter_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  filter_->setMinimumContentsLength(8);
  auto* top = new QHBoxLayout;
  top->addWidget(shown_, 1);
  top->addWidget(filter_);
  top->addWidget(remove_);
  layout->addLayout(top);
  layout->addWidget(list_, 1);
  connect(remove_, &QPushButton::clicked, this, &SamplesPanel::removeSelected);
  connect(document_, &EditorDocument::clicksChanged, this, &SamplesPanel::refresh);
  connect(document_, &EditorDocument::classesChanged, this, [this] {
    refreshFilter();
    refresh();
  });
  connect(frames_, &FrameLibrary::framesChanged, this, &SamplesPanel::refresh);
  connect(frames_, &FrameLibrary::currentChanged, this, &SamplesPanel::showShownFrame);
  connect(filter_, qOverload<int>(&QComboBox::currentIndexChanged), this, &SamplesPanel::refresh);
  connect(list_, &QListWidget::itemDoubleClicked, this, [this](QListWidgetItem* item) {
    const auto& clicks = document_->clicks();
    const std::size_t i = item->data(Qt::UserRole).toULongLong();
    if (i >= clicks.size()) return;
    const int frame = frames_->indexOfClickFrame(clicks[i].frame);
    if (frame >= 0) frames_->setCurrentIndex(frame);
  });
  refreshFilter();
  refresh();
  showShownFrame();
}

void SamplesPanel::refreshFilter() {
  const QVariant chosen = filter_->currentData();
  const QSignalBlocker block(filter_);
  filter_->clear();
  filter_->addItem(tr("All classes"), kAllClasses);
  const ctab::ClassSet& classes = document_->classes();
  for (int bit = 0; bit < classes.size(); ++bit)
    filter_->addItem(QPixmap::fromImage(classSwatch(ctab::ClassBits(1u << bit), classes, 12)),
                     QString::fromStdString(classes.at(bit).name), bit);
  filter_->addItem(tr("none"), ctab::kNoClass);
  const int at = filter_->findData(chosen);
  filter_->setCurrentIndex(at >= 0 ? at : 0);
}

void SamplesPanel::showShownFrame() {
  const Frame* frame = frames_->current();
  shown_->setText(frame ? tr("On screen: %1").arg(QFileInfo(frame->path).fileName())
                        : tr("No frame on screen"));
  shown_->setToolTip(shown_->text());
}

void SamplesPanel::refresh() {
  list_->clear();
  const auto& clicks = document_->clicks();
  const int only = filter_->currentData().isValid() ? filter_->currentData().toInt() : kAllClasses;
  const ctab::ClassSet& classes = document_->classes();
  const std::vector<std::string> open = frames_->paths();
  // Newest first: the click just made is the one to look at (or to take back).
  for (std::size_t n = clicks.size(); n-- > 0;) {
    const ctab::CalibrationClick& c = clicks[n];
    const bool none = c.classBit < 0 || c.classBit >= classes.size();
    if (only != kAllClasses && (none ? ctab::kNoClass : c.classBit) != only) continue;
    const bool present = ctab::clickFrameIsOpen(c.frame, open);
    auto* item = new QListWidgetItem(
        tr("%1 \u2014 %2 (%3, %4), %n pixel(s)%5", "", int(c.colours.size()))
            .arg(none ? tr("none") : QString::fromStdString(classes.at(c.classBit).name))
            .arg(QFileInfo(QString::fromStdString(c.frame)).fileName())
            .arg(int(c.x))
            .arg(int(c.y))
            .arg(present ? QString() : tr(" \u2014 frame not open")),
        list_);
    if (!none)
      item->setIcon(
          QPixmap::fromImage(classSwatch(ctab::ClassBits(1u << c.classBit), classes, 12)));
    if (!present) item->setForeground(palette().color(QPalette::Disabled, QPalette::Text));
    item->setData(Qt::UserRole, qulonglong(n));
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
