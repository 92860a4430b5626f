// Damaged and hostile files never crash or hang a reader: random mutations of valid
// files of every format, run under AddressSanitizer in CI.
#include <gtest/gtest.h>
#include <random>

#include "ctab/evaluation.h"
#include "ctab/formats/c64_format.h"
#include "ctab/formats/cdt_format.h"
#include "ctab/formats/ctab_format.h"
#include "ctab/formats/raw_format.h"
#include "ctab/image_io.h"

#include "test_support.h"

namespace ctab {
namespace {

using test::mutate;

// A failure must be one line that names the file.
template <typename R>
void expectNamedError(const R& result, const std::string& path) {
  if (result.ok()) return;
  const std::string& m = result.error().message;
  EXPECT_EQ(m.rfind(path, 0), 0u) << m;
  EXPECT_EQ(m.find('\n'), std::string::npos) << m;
}

TableDocument sampleDoc() {
  std::mt19937 rng(1);
  TableDocument doc;
  doc.table = test::randomTable(rng, 7, true, 0.05);
  doc.metadata = {{"venue", "x"}};
  return doc;
}

TEST(DecoderRobustness, CtabC64RawAndCdtSurviveRandomDamage) {
  std::mt19937 rng(77);
  const TableDocument doc = sampleDoc();
  const Bytes ctab = encodeCtab(doc);
  const Bytes c64 = encodeC64({ClassSet::bhuman(), doc.table, {}}, "t.c64").value();
  const Bytes raw = encodeRaw(doc.table);
  const std::string cdtText =
      formatCdt({ColorDetectionTable::fromTable(doc.table, doc.classes), doc.metadata});
  const Bytes cdt(cdtText.begin(), cdtText.end());
  int accepted = 0;
  for (int i = 0; i < 1500; ++i) {
    const auto fromCtab = decodeCtab(mutate(ctab, rng), "t.ctab");
    accepted += fromCtab.ok();
    expectNamedError(fromCtab, "t.ctab");
    expectNamedError(decodeC64(mutate(c64, rng), "t.c64"), "t.c64");
    expectNamedError(decodeRaw(mutate(raw, rng), "t.raw", ClassSet::defaults()), "t.raw");
    const Bytes text = mutate(cdt, rng);
    expectNamedError(parseCdt(std::string(text.begin(), text.end()), "t.cdt"), "t.cdt");
  }
  EXPECT_EQ(accepted, 0) << "the CRC catches every damaged .ctab";
}

TEST(DecoderRobustness, LabelImagesAndMappingsSurviveRandomDamage) {
  test::ScratchDir dir;
  ClassImage labels(17, 9);
  for (std::size_t i = 0; i < labels.pixels.size(); ++i)
    labels.pixels[i] = static_cast<ClassBits>(i);
  ASSERT_TRUE(writePgm(dir.file("l.pgm"), labels).ok());
  ASSERT_TRUE(writeClassPng(dir.file("c.png"), labels, ClassSet::defaults()).ok());
  const Bytes pgm = readFileBytes(dir.file("l.pgm")).value();
  const Bytes png = readFileBytes(dir.file("c.png")).value();
  std::mt19937 rng(5);
  for (int i = 0; i < 300; ++i) {
    test::writeBytes(dir.file("m.pgm"), mutate(pgm, rng));
    expectNamedError(loadLabelImage(dir.file("m.pgm")), dir.file("m.pgm"));
    test::writeBytes(dir.file("m.png"), mutate(png, rng));
    expectNamedError(loadImageFile(dir.file("m.png")), dir.file("m.png"));
    expectNamedError(loadLabelImage(dir.file("m.png")), dir.file("m.png"));
    const std::string map = "suffix _1 _0\n0 none\n127 white\n";
    const Bytes m = mutate(Bytes(map.begin(), map.end()), rng);
    expectNamedError(
        TruthMapping::parse(std::string(m.begin(), m.end()), "t.map", ClassSet::defaults()),
        "t.map");
  }
}

}  // namespace
}  // namespace ctab
