#include "panels/pixel_readout.h"

#include "document/editor_document.h"
#include "document/frame_library.h"
#include "preview/segmentation_preview.h"

namespace studio {

PixelReadout::PixelReadout(EditorDocument* document, FrameLibrary* frames,
                           SegmentationPreview* preview, QWidget* parent)
    : QLabel(parent), document_(document), frames_(frames), preview_(preview) {
  setObjectName("hoverLabel");
  setTextFormat(Qt::PlainText);
  connect(preview_, &SegmentationPreview::updated, this, &PixelReadout::refresh);
  connect(document_, &EditorDocument::tableChanged, this, &PixelReadout::refresh);
  connect(frames_, &FrameLibrary::currentChanged, this, &PixelReadout::refresh);
}

void PixelReadout::refresh() {
  if (pixel_) showPixel(*pixel_);
  if (cell_) showCell(cell_->level, cell_->cb, cell_->cr);
}

void PixelReadout::showPixel(QPoint pixel) {
  const Frame* frame = frames_->current();
  pixel_ = pixel.x() < 0 ? std::nullopt : std::optional<QPoint>(pixel);
  if (pixel.x() >= 0) cell_.reset();
  if (!frame || pixel.x() < 0 || pixel.x() >= frame->view().width ||
      pixel.y() >= frame->view().height) {
    clear();
    return;
  }
  std::uint8_t p[3];
  ctab::pixelAt(frame->view(), pixel.x(), pixel.y(), p);
  const ctab::ClassSet& classes = document_->classes();
  const ctab::ClassBits cell = document_->table().classify(p[0], p[1], p[2]);
  QString text = tr("x %1  y %2   Y %3 Cb %4 Cr %5   cell %6")
                     .arg(pixel.x())
                     .arg(pixel.y())
                     .arg(p[0])
                     .arg(p[1])
                     .arg(p[2])
                     .arg(QString::fromStdString(classes.describe(cell)));
  if (!preview_->isStale()) {
    const ctab::PixelExplanation e = preview_->explain(pixel.x(), pixel.y());
    if (e.votedRegion) {
      QStringList votes;
      for (int c = 0; c < ctab::kMaxClasses; ++c)
        if (e.raw & (1u << c))
          votes << QString("%1 %2")
                       .arg(QString::fromStdString(classes.describe(ctab::ClassBits(1u << c))))
                       .arg(e.votes[static_cast<std::size_t>(c)]);
      text += tr("   region of %1 runs, votes: %2 (threshold %3) \u2192 %4")
                  .arg(e.regionRuns)
                  .arg(votes.join(", "))
                  .arg(e.threshold)
                  .arg(e.resolved ? QString::fromStdString(classes.describe(e.resolved))
                                  : tr("deleted"));
    } else {
      text += tr("   \u2192 %1").arg(QString::fromStdString(classes.describe(e.resolved)));
    }
  }
  setText(text);
}

void PixelReadout::showCell(int level, int cb, int cr) {
  if (cb < 0) {
    cell_.reset();
    clear();
    return;
  }
  cell_ = Cell{level, cb, cr};
  pixel_.reset();
  const ctab::ClassBits cell = document_->table().cell(ctab::CellCoord{level, cb, cr});
  setText(tr("cell Y %1 Cb %2 Cr %3 (colours Y %4-%5, Cb %6-%7, Cr %8-%9)   %10")
              .arg(level)
              .arg(cb)
              .arg(cr)
              .arg(level * 4)
              .arg(level * 4 + 3)
              .arg(cb * 4)
              .arg(cb * 4 + 3)
              .arg(cr * 4)
              .arg(cr * 4 + 3)
              .arg(QString::fromStdString(document_->classes().describe(cell))));
}

}  // namespace studio
