// Other teams' formats: every damage a reader refuses gets one line naming the file
// and the problem, and random damage never crashes or hangs one.
#include <gtest/gtest.h>

#include "foreign_test_support.h"

namespace ctab {
namespace {

using namespace test;  // the foreign-format helpers (foreign_test_support.h)

// A failure is one line that names the file and contains `what`.
void expectError(const Result<TableDocument>& r, const std::string& path, const std::string& what) {
  ASSERT_FALSE(r.ok()) << path << " was accepted";
  const std::string& m = r.error().message;
  EXPECT_NE(m.find(path + ": "), std::string::npos) << m;
  EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  EXPECT_NE(m.find(what), std::string::npos) << m;
}

TEST(ForeignFormats, DamagedFilesGiveOneLineNamingTheFileAndTheProblem) {
  ScratchDir dir;
  auto load = [&](const std::string& name, const Bytes& bytes, const std::string& format = "") {
    test::writeBytes(dir.file(name), bytes);
    LoadOptions o;
    o.format = format;
    return loadTable(dir.file(name), o);
  };
  auto text = [](const std::string& s) { return Bytes(s.begin(), s.end()); };
  expectError(load("a.lut", Bytes(100, 0)), dir.file("a.lut"), "exactly 2097152");
  Bytes lut(2097152, 0);
  lut[77] = 11;
  expectError(load("b.lut", lut), dir.file("b.lut"), "cell 77 holds 11");
  Bytes naoth(262144, 0);
  naoth[5] = 12;
  expectError(load("c.c64", naoth, "naoth"), dir.file("c.c64"), "cell 5 holds 12");
  Bytes upenn(262144, 0);
  upenn[6] = 0x40;
  expectError(load("d.raw", upenn, "upenn"), dir.file("d.raw"), "cell 6 holds 64");
  Bytes mtb(2097152, 0x80);  // the drawing bit alone means nothing: accepted
  EXPECT_TRUE(load("e.mtb", mtb).ok());
  expectError(load("f.xml", text("<VarXML><Var name=\"LUT Data\" type=\"blob\">AAAA</Var>")),
              dir.file("f.xml"), "broken XML");
  expectError(
      load("g.xml", text("<VarXML><Var name=\"LUT Data\" type=\"blob\">AA!A</Var></VarXML>")),
      dir.file("g.xml"), "broken base64");
  expectError(
      load("h.xml", text("<VarXML><Var name=\"LUT Data\" type=\"blob\">AAAA</Var></VarXML>")),
      dir.file("h.xml"), "holds 3 bytes");
  expectError(load("i.xml", text("<Other/>")), dir.file("i.xml"), "no VarXML");
  const Bytes bz = exported("t.nnmc.bz2", oneOrangeCell());
  Bytes badBz = bz;
  badBz[badBz.size() / 2] ^= 0x55;
  expectError(load("j.nnmc.bz2", badBz), dir.file("j.nnmc.bz2"), "bzip2");
  expectError(load("k.nnmc.bz2", Bytes(bz.begin(), bz.begin() + static_cast<long>(bz.size() / 2))),
              dir.file("k.nnmc.bz2"), "bzip2");
  expectError(load("l.yaml", text("bits:\n  y: 6\n  cb: 6\n  cr: 6\nlut: uuu")), dir.file("l.yaml"),
              "lut has 3 letters");
  expectError(load("m.yaml", text("bits: [\n")), dir.file("m.yaml"), "broken YAML");
  expectError(load("n.yaml", text("bits:\n  y: 9\n  cb: 6\n  cr: 6\nlut: u")), dir.file("n.yaml"),
              "not 1 to 8");
  std::string badLetter = "bits:\n  y: 1\n  cb: 1\n  cr: 1\nlut: uuuuuuuz";
  expectError(load("o.yaml", text(badLetter)), dir.file("o.yaml"), "cell 7 holds 122");
}

// Random damage never crashes or hangs a reader; a failure is one line naming the file.
TEST(ForeignFormats, EveryReaderSurvivesRandomDamage) {
  std::mt19937 rng(404);
  ScratchDir dir;
  for (const ForeignFormat* f : foreignFormats()) {
    const TableDocument doc = randomTableFor(f->spec, rng);
    ConversionReport report;
    const std::string path =
        dir.file("t." + (f->extensions.empty() ? std::string("raw") : f->extensions.front()));
    auto grid = exportForeign(f->spec, doc, {}, path, report);
    ASSERT_TRUE(grid.ok());
    const Bytes good = f->encode(grid.value(), path, f->spec).value();
    for (int i = 0; i < 40; ++i) {
      const Bytes b = test::mutate(good, rng);
      auto decoded = f->decode(b, path, f->spec);
      if (!decoded) {
        EXPECT_EQ(decoded.error().message.rfind(path + ": ", 0), 0u) << decoded.error().message;
        EXPECT_EQ(decoded.error().message.find('\n'), std::string::npos);
        continue;
      }
      ConversionReport r;
      auto imported = importForeign(f->spec, decoded.value(), {}, path, r);
      if (!imported) {
        EXPECT_EQ(imported.error().message.rfind(path + ": ", 0), 0u) << imported.error().message;
        EXPECT_EQ(imported.error().message.find('\n'), std::string::npos);
      }
    }
  }
}

}  // namespace
}  // namespace ctab
