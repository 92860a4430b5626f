// Every fast row kernel equals the portable C kernel byte for byte, at odd widths.
#include <gtest/gtest.h>
#include <random>

#include "segmentation/row_kernels.h"
#include "test_support.h"

namespace ctab::detail {
namespace {

const int kWidths[] = {1,  2,  3,  4,  15,  16,  17,  31,  32,   33,  34,
                       63, 64, 65, 66, 127, 129, 640, 641, 1280, 1281};

TEST(RowKernels, TheBestKernelsAreNamedAndSupported) {
  const auto sets = supportedKernels();
  ASSERT_FALSE(sets.empty());
  EXPECT_STREQ(sets.front()->name, "C");
  EXPECT_EQ(&bestKernels(), sets.back());
  std::cout << "[ info ] kernels on this CPU:";
  for (const auto* s : sets)
    std::cout << " " << s->name;
  std::cout << "\n";
}

TEST(RowKernels, ClassifyEqualsThePortableKernel) {
  std::mt19937 rng(1);
  const ColorTable table = test::randomTable(rng, 8, true, 0.7);
  const RowKernels& ref = portableKernels();
  std::vector<ClassBits> reordered;
  reorderForPext(table, reordered);
  for (const RowKernels* k : supportedKernels()) {
    const ClassBits* lut = k->pextOrderTable ? reordered.data() : table.data();
    for (int width : kWidths) {
      for (PixelFormat format :
           {PixelFormat::Ycbcr444, PixelFormat::Yuyv422, PixelFormat::YuyvMacroPixel}) {
        if (format == PixelFormat::Yuyv422 && width % 2) continue;
        // The row ends exactly at the buffer's end, so an over-read would be caught by
        // sanitizers, and the bytes past `width` outputs must stay untouched.
        std::vector<std::uint8_t> src(static_cast<std::size_t>(rowBytes(format, width)));
        for (auto& b : src)
          b = static_cast<std::uint8_t>(rng());
        std::vector<ClassBits> want(static_cast<std::size_t>(width) + 8, 0xAB), got = want;
        ref.classifyFor(format)(src.data(), table.data(), want.data(), width);
        k->classifyFor(format)(src.data(), lut, got.data(), width);
        ASSERT_EQ(got, want) << k->name << " " << formatName(format) << " width " << width;
      }
    }
  }
}

TEST(RowKernels, ReorderedTableHoldsEveryCellAtItsPextIndex) {
  std::mt19937 rng(3);
  const ColorTable table = test::randomTable(rng, 8, true, 0.7);
  std::vector<ClassBits> reordered;
  reorderForPext(table, reordered);
  ASSERT_EQ(reordered.size(), static_cast<std::size_t>(kTableCells));
  for (std::uint32_t i = 0; i < kTableCells; ++i) {
    const CellCoord c = cellCoord(i);
    ASSERT_EQ(reordered[static_cast<std::size_t>(c.y | c.cb << 6 | c.cr << 12)], table.cell(i))
        << i;
  }
}

TEST(RowKernels, AnUpdatedReorderedTableEqualsOneLaidOutAnew) {
  std::mt19937 rng(4);
  ColorTable table = test::randomTable(rng, 8, true, 0.7);
  std::vector<ClassBits> laidOut, updated, fresh;
  updateReorderedForPext(table, laidOut, updated);  // nothing laid out yet: all of it
  reorderForPext(table, fresh);
  ASSERT_EQ(updated, fresh);
  for (int edit = 0; edit < 40; ++edit) {
    // Strokes of every size, single cells, and a whole new table now and then.
    if (edit % 13 == 12) {
      table = test::randomTable(rng, 8, true, 0.5);
    } else {
      const auto colour = Ycbcr{static_cast<std::uint8_t>(rng()), static_cast<std::uint8_t>(rng()),
                                static_cast<std::uint8_t>(rng())};
      table.paint(colour, static_cast<int>(rng() % 12), PaintOp::SetExclusive,
                  static_cast<ClassBits>(rng() % 256));
      table.setCell(static_cast<std::uint32_t>(rng() % kTableCells),
                    static_cast<ClassBits>(rng() % 256));
    }
    updateReorderedForPext(table, laidOut, updated);
    reorderForPext(table, fresh);
    ASSERT_EQ(updated, fresh) << "edit " << edit;
    ASSERT_TRUE(std::equal(laidOut.begin(), laidOut.end(), table.data())) << "edit " << edit;
  }
}

TEST(RowKernels, EncodeRunsEqualsThePortableKernel) {
  std::mt19937 rng(2);
  for (const RowKernels* k : supportedKernels()) {
    for (int width : kWidths) {
      for (int changeOdds : {1, 2, 5, 40, 1000}) {  // from every pixel a run to one run
        std::vector<ClassBits> classes(static_cast<std::size_t>(width));
        ClassBits cur = 0;
        for (auto& c : classes) {
          if (rng() % changeOdds == 0) cur = static_cast<ClassBits>(rng() % 4 == 0 ? 0 : rng());
          c = cur;
        }
        std::vector<ctab::Run> want(static_cast<std::size_t>(width)),
            got(static_cast<std::size_t>(width));
        std::vector<std::uint16_t> scratch(encodeScratchSize(width));
        const auto nWant =
            portableKernels().encodeRuns(classes.data(), width, 7, want.data(), scratch.data());
        const auto nGot = k->encodeRuns(classes.data(), width, 7, got.data(), scratch.data());
        ASSERT_EQ(nGot, nWant) << k->name << " width " << width << " odds " << changeOdds;
        for (std::uint32_t i = 0; i < nWant; ++i) {
          ASSERT_EQ(got[i].x0, want[i].x0) << k->name << " width " << width;
          ASSERT_EQ(got[i].x1, want[i].x1) << k->name << " width " << width;
          ASSERT_EQ(got[i].y, want[i].y);
          ASSERT_EQ(got[i].cls, want[i].cls);
        }
      }
    }
  }
}

}  // namespace
}  // namespace ctab::detail
