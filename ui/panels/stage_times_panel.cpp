#include "panels/stage_times_panel.h"

#include <QHeaderView>
#include <QTableWidget>
#include <QVBoxLayout>

#include "preview/segmentation_preview.h"

namespace studio {

StageTimesPanel::StageTimesPanel(SegmentationPreview* preview, QWidget* parent)
    : QWidget(parent), preview_(preview), stages_(new QTableWidget(StageStatistics::kRows, 4, this)) {
  stages_->setObjectName("stageTable");
  stages_->setHorizontalHeaderLabels({tr("last"), tr("min"), tr("max"), tr("mean")});
  QStringList rows;
  for (const char* name : ctab::StageTimings::names())
    rows << QString::fromLatin1(name);
  rows << tr("total");
  stages_->setVerticalHeaderLabels(rows);
  stages_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  stages_->setSelectionMode(QAbstractItemView::NoSelection);
  stages_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  stages_->horizontalHeader()->setMinimumSectionSize(
      stages_->fontMetrics().horizontalAdvance("00.000") + 8);
  stages_->verticalHeader()->setSectionResizeMode(QHeaderView::Fixed);
  // The style's minimum row height would otherwise win over the compact default.
  stages_->verticalHeader()->setMinimumSectionSize(stages_->fontMetrics().height() + 2);
  stages_->verticalHeader()->setDefaultSectionSize(stages_->fontMetrics().height() + 2);
  stages_->setToolTip(tr("Milliseconds per stage of the live segmentation (Röfer 2007, Fig. 3)"));
  for (int r = 0; r < StageStatistics::kRows; ++r)
    for (int c = 0; c < 4; ++c) {
      auto* item = new QTableWidgetItem;
      item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      stages_->setItem(r, c, item);
    }
  // A short dock scrolls the rows instead of taking height from the colour space.
  stages_->setMinimumHeight(stages_->horizontalHeader()->sizeHint().height() +
                            2 * stages_->verticalHeader()->defaultSectionSize());
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(stages_);
  connect(preview_, &SegmentationPreview::updated, this, &StageTimesPanel::refresh);
  refresh();
}

QSize StageTimesPanel::sizeHint() const {
  const int rows = stages_->horizontalHeader()->sizeHint().height() +
                   StageStatistics::kRows * stages_->verticalHeader()->defaultSectionSize() + 4;
  return {QWidget::sizeHint().width(), rows + 8};
}

void StageTimesPanel::refresh() {
  const StageStatistics& s = preview_->statistics();
  for (int r = 0; r < StageStatistics::kRows; ++r) {
    const double values[4] = {s.last(r), s.min(r), s.max(r), s.mean(r)};
    for (int c = 0; c < 4; ++c)
      stages_->item(r, c)->setText(s.frames() ? QString::number(values[c], 'f', 3) : "-");
  }
}

}  // namespace studio
