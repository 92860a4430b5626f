#include "panels/statistics_panel.h"

#include <QLabel>
#include <QVBoxLayout>

#include "panels/share_text.h"
#include "preview/segmentation_preview.h"

namespace studio {

StatisticsPanel::StatisticsPanel(SegmentationPreview* preview, QWidget* parent)
    : QWidget(parent), preview_(preview), shares_(new QLabel(this)) {
  shares_->setObjectName("frameShares");
  // Three lines, never wrapped: dock layouts size by the hint, not by height-for-width.
  shares_->setWordWrap(false);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(shares_);
  layout->addStretch(1);
  connect(preview_, &SegmentationPreview::updated, this, &StatisticsPanel::refresh);
  refresh();
}

void StatisticsPanel::refresh() {
  const ctab::SegmentationSummary& m = preview_->summary();
  if (m.pixels == 0) {
    shares_->setText(tr("No frame\n\n"));
    return;
  }
  auto pct = [&](std::uint64_t n) { return shareText(double(n) / double(m.pixels)); };
  shares_->setText(
      tr("Pixels none %1, ambiguous %2\nof which resolved %3, deleted %4\nBlobs %5")
          .arg(pct(m.none), pct(m.ambiguous), pct(m.resolved), pct(m.ambiguous - m.resolved))
          .arg(m.blobs));
}

}  // namespace studio
