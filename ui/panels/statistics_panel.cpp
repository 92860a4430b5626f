#include "panels/statistics_panel.h"

#include <QCheckBox>
#include <QHeaderView>
#include <QLabel>
#include <QSettings>
#include <QTableWidget>
#include <QVBoxLayout>

#include "preview/segmentation_preview.h"

namespace studio {

StatisticsPanel::StatisticsPanel(SegmentationPreview* preview, QWidget* parent)
    : QWidget(parent),
      preview_(preview),
      showStages_(new QCheckBox(tr("Stage times (ms)"), this)),
      stages_(new QTableWidget(StageStatistics::kRows, 4, this)),
      shares_(new QLabel(this)) {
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
  // Every row visible at once: the table is small and read at a glance.
  stages_->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  stages_->setFixedHeight(stages_->horizontalHeader()->sizeHint().height() +
                          StageStatistics::kRows * stages_->verticalHeader()->defaultSectionSize() +
                          4);
  shares_->setObjectName("frameShares");
  // Three lines, never wrapped: dock layouts size by the hint, not by height-for-width.
  shares_->setWordWrap(false);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(shares_);
  layout->addWidget(showStages_);
  layout->addWidget(stages_);
  layout->addStretch(1);
  showStages_->setObjectName("stageTimesToggle");
  showStages_->setToolTip(tr("Show the milliseconds each stage of the live segmentation takes"));
  const bool shown = QSettings().value("statistics/stageTimes", false).toBool();
  showStages_->setChecked(shown);
  stages_->setVisible(shown);
  connect(showStages_, &QCheckBox::toggled, this, [this](bool on) {
    stages_->setVisible(on);
    QSettings().setValue("statistics/stageTimes", on);
    emit stagesShown(on);
  });
  connect(preview_, &SegmentationPreview::updated, this, &StatisticsPanel::refresh);
  refresh();
}

void StatisticsPanel::refresh() {
  const StageStatistics& s = preview_->statistics();
  for (int r = 0; r < StageStatistics::kRows; ++r) {
    const double values[4] = {s.last(r), s.min(r), s.max(r), s.mean(r)};
    for (int c = 0; c < 4; ++c)
      stages_->item(r, c)->setText(s.frames() ? QString::number(values[c], 'f', 3) : "-");
  }
  const ctab::SegmentationSummary& m = preview_->summary();
  if (m.pixels == 0) {
    shares_->setText(tr("No frame\n\n"));
    return;
  }
  auto pct = [&](std::uint64_t n) { return QString::number(100.0 * n / m.pixels, 'f', 1) + " %"; };
  shares_->setText(
      tr("Pixels none %1, ambiguous %2\nof which resolved %3, deleted %4\nBlobs %5")
          .arg(pct(m.none), pct(m.ambiguous), pct(m.resolved), pct(m.ambiguous - m.resolved))
          .arg(m.blobs));
}

}  // namespace studio
