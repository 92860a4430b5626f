// The bundled starting table and sample images, as a new user first sees them.
#include <filesystem>
#include <gtest/gtest.h>

#include "ctab/evaluation.h"
#include "ctab/image_io.h"
#include "ctab/segmentation.h"
#include "ctab/table_io.h"

namespace ctab {
namespace {

const std::string kSource = CTAB_SOURCE_DIR;

TEST(DefaultTable, IsTheConvertedCdtWithAmbiguousCells) {
  auto ctab = loadTable(kSource + "/resources/default.ctab");
  ASSERT_TRUE(ctab.ok()) << ctab.error().message;
  auto cdt = loadTable(kSource + "/resources/default.cdt");
  ASSERT_TRUE(cdt.ok()) << cdt.error().message;
  EXPECT_EQ(ctab->table, cdt->table)
      << "regenerate: ctab convert resources/default.cdt resources/default.ctab";
  EXPECT_EQ(ctab->classes, ClassSet::defaults());
  EXPECT_GT(computeStats(ctab->table).ambiguous, 1000u);
}

// The quality claim of docs/QUALITY.md on the bundled frames: with a table whose
// shared colours are ambiguous, resolving regions beats both baselines.
TEST(DefaultTable, AmbiguousModeBeatsPlainAndModeFilterOnTheSampleImages) {
  auto doc = loadTable(kSource + "/resources/default.ctab");
  ASSERT_TRUE(doc.ok());
  const SegmentationMode modes[] = {SegmentationMode::Ambiguous, SegmentationMode::Plain,
                                    SegmentationMode::ModeFilter};
  Evaluation e[3];
  int frames = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kSource + "/sample_images")) {
    if (entry.path().extension() != ".png") continue;
    auto image = loadImageFile(entry.path().string());
    ASSERT_TRUE(image.ok()) << image.error().message;
    auto truth =
        loadTruth(kSource + "/sample_images/truth", entry.path().stem().string(), std::nullopt);
    ASSERT_TRUE(truth.ok()) << truth.error().message;
    for (int m = 0; m < 3; ++m) {
      SegmenterOptions options;
      options.mode = modes[m];
      Segmenter segmenter(options);
      Segmentation seg;
      ASSERT_TRUE(segmenter.segment(image->view, doc->table, seg).ok());
      ClassImage predicted;
      renderRuns(seg.runs, seg.width, seg.height, predicted);
      e[m].add(predicted, truth.value(), seg.blobs, 0);
    }
    ++frames;
  }
  ASSERT_GE(frames, 4);
  EXPECT_GT(e[0].accuracy(), e[1].accuracy());
  EXPECT_GT(e[0].accuracy(), e[2].accuracy());
  EXPECT_GT(e[0].meanIou(), e[1].meanIou());
  EXPECT_GT(e[0].meanIou(), e[2].meanIou());
  EXPECT_GT(e[0].accuracy(), 0.9);
  EXPECT_GE(e[0].ball.found, frames - 1);
}

}  // namespace
}  // namespace ctab
