// Other teams' formats (../shared/spec/foreign-formats.md): the spec's worked example
// (the single orange cell Y=100, Cb=120, Cr=200) byte for byte both ways, every
// class's value, and exact round trips of random tables.
#include <bzlib.h>
#include <gtest/gtest.h>

#include "foreign_test_support.h"

namespace ctab {
namespace {

using namespace test;  // the foreign-format helpers (foreign_test_support.h)

TEST(ForeignFormats, WorkedExampleIsWrittenByteForByte) {
  const TableDocument doc = oneOrangeCell();
  const std::vector<std::size_t> yFirst = {826980, 826981, 827108, 827109,
                                           843364, 843365, 843492, 843493};
  const std::vector<std::size_t> crFirst = {1646130, 1646131, 1646258, 1646259,
                                            1662514, 1662515, 1662642, 1662643};
  EXPECT_EQ(differing(exported("t.lut", doc), 0), subCells(yFirst, 0x06));
  EXPECT_EQ(differing(exported("t.col", doc), 0), subCells(yFirst, 0x03));
  EXPECT_EQ(differing(exported("t.mtb", doc), 0), subCells(crFirst, 0x10));
  EXPECT_EQ(differing(exported("t.nnmc", doc), 9), subCells(crFirst, 0x00));
  SaveOptions naoth, upenn;
  naoth.format = "naoth";
  upenn.format = "upenn";
  EXPECT_EQ(differing(exported("t.c64", doc, naoth), 0), subCells({kOrangeCell}, 0x01));
  EXPECT_EQ(differing(exported("t.raw", doc, upenn), 0), subCells({kOrangeCell}, 0x01));
  for (const Bytes& b : {exported("t.lut", doc), exported("t.col", doc), exported("t.mtb", doc),
                         exported("t.nnmc", doc)})
    EXPECT_EQ(b.size(), 2097152u);

  const Bytes yaml = exported("LookUpTable.yaml", doc);
  const std::string text(yaml.begin(), yaml.end());
  ASSERT_EQ(text.size(), 34u + 262144u);
  EXPECT_EQ(text.substr(0, 34), "bits:\n  y: 6\n  cb: 6\n  cr: 6\nlut: ");
  EXPECT_EQ(text[104404], 'o');
  EXPECT_EQ(std::count(text.begin() + 34, text.end(), 'u'), 262143);

  // rUNSWift's tool writes bzip2 at level 9; ours must decompress to the raw file.
  const Bytes bz = exported("top.nnmc.bz2", doc);
  ASSERT_GE(bz.size(), 3u);
  EXPECT_EQ(std::string(bz.begin(), bz.begin() + 3), "BZh");
  std::vector<char> out(2097152 + 1);
  unsigned size = static_cast<unsigned>(out.size());
  std::vector<char> in(bz.begin(), bz.end());
  ASSERT_EQ(BZ2_bzBuffToBuffDecompress(out.data(), &size, in.data(),
                                       static_cast<unsigned>(in.size()), 0, 0),
            BZ_OK);
  EXPECT_EQ(Bytes(out.begin(), out.begin() + size), exported("t.nnmc", doc));
}

TEST(ForeignFormats, SslVisionLutMatchesTheWorkedExampleLineAndColumn) {
  // SSL-Vision's cell (6, 30, 50) covers our Y levels 24-27: all orange, nothing to merge.
  TableDocument doc{ClassSet::fromNames({"orange"}).value(), ColorTable(), {}};
  for (int y = 24; y < 28; ++y)
    (void)doc.table.setCell(cellIndex(CellCoord{y, 30, 50}), 1);
  ConversionReport report;
  const Bytes xml = exported("robocup-ssl-cam-0-lut-yuv.xml", doc, {}, &report);
  EXPECT_TRUE(report.decided.empty()) << report.policyLine();
  std::string text(xml.begin(), xml.end());
  ASSERT_EQ(text.rfind("\xEF\xBB\xBF<?xml version=\"1.0\" encoding=\"utf-8\"?>\n", 0), 0u);
  // SSL-Vision's writer (its XML library's formatted output), byte for byte: the text
  // on a line of its own two tabs in, the closing tag on the next one tab in (issue 30:
  // five whitespace bytes differed).
  const std::string open = "<VarXML>\n\t<Var name=\"LUT Data\" type=\"blob\">\n\t\t";
  const std::string close = "\n\t</Var>\n</VarXML>\n";
  ASSERT_NE(text.find(open), std::string::npos);
  ASSERT_EQ(text.size() - text.rfind(close), close.size());
  const auto begin = text.find(open) + open.size();
  const auto end = text.rfind(close);
  std::vector<std::string> lines;
  std::string body = text.substr(begin, end - begin), line;
  for (char c : body) {
    if (c == '\n') {
      lines.push_back(line);
      line.clear();
    } else {
      line += c;
    }
  }
  lines.push_back(line);
  ASSERT_EQ(lines.size(), 2428u);  // 2,427 newlines
  std::size_t chars = 0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    chars += lines[i].size();
    if (i + 1 < lines.size()) {
      EXPECT_EQ(lines[i].size(), 72u) << i;
    }
  }
  EXPECT_EQ(chars, 174764u);
  EXPECT_EQ(lines.back().size(), 20u);
  EXPECT_EQ(lines.back().substr(12), "AAAAAAA=");
  EXPECT_EQ(lines[491].substr(40, 4), "AAAC");  // line 492, columns 41-44
  std::size_t quadsNotEmpty = 0;
  for (const auto& l : lines)
    for (std::size_t q = 0; q + 4 <= l.size(); q += 4)
      quadsNotEmpty += l.substr(q, 4) != "AAAA" && l.substr(q, 4) != "AAA=";
  EXPECT_EQ(quadsNotEmpty, 1u);

  // Read back: the one SSL cell is our four Y levels again.
  auto back = loaded("lut.xml", xml);
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back->classes.size(), 1);
  EXPECT_EQ(back->classes.at(0).name, "orange");
  EXPECT_EQ(back->table, doc.table);
}

TEST(ForeignFormats, HandMadeFilesOfTheWorkedExampleReadAsTheOneCell) {
  const TableDocument want = oneOrangeCell();
  auto fileOf = [](std::size_t size, std::uint8_t background,
                   const std::vector<std::pair<std::size_t, int>>& set) {
    Bytes b(size, background);
    for (const auto& [at, v] : set)
      b[at] = static_cast<std::uint8_t>(v);
    return b;
  };
  struct Case {
    std::string name, format;
    Bytes bytes;
  };
  const std::vector<std::size_t> yFirst = {826980, 826981, 827108, 827109,
                                           843364, 843365, 843492, 843493};
  const std::vector<std::size_t> crFirst = {1646130, 1646131, 1646258, 1646259,
                                            1662514, 1662515, 1662642, 1662643};
  std::string yaml = "bits:\n  y: 6\n  cb: 6\n  cr: 6\nlut: " + std::string(262144, 'u');
  yaml[104404] = 'o';
  const std::vector<Case> cases = {
      {"a.lut", "", fileOf(2097152, 0, subCells(yFirst, 6))},
      {"a.col", "", fileOf(2097152, 0, subCells(yFirst, 3))},
      {"a.mtb", "", fileOf(2097152, 0, subCells(crFirst, 0x10))},
      {"a.nnmc", "", fileOf(2097152, 9, subCells(crFirst, 0))},
      {"colortable.c64", "", fileOf(262144, 0, {{kOrangeCell, 1}})},
      {"a.raw", "upenn", fileOf(262144, 0, {{kOrangeCell, 1}})},
      {"LookUpTable.yaml", "", Bytes(yaml.begin(), yaml.end())},
  };
  for (const Case& c : cases) {
    LoadOptions o;
    o.format = c.format;
    ConversionReport report;
    o.report = &report;
    auto doc = loaded(c.name, c.bytes, o);
    ASSERT_TRUE(doc.ok()) << c.name << ": " << doc.error().message;
    EXPECT_EQ(doc->classes.size(), 1) << c.name;
    EXPECT_EQ(doc->classes.at(0).name, "orange") << c.name;
    EXPECT_EQ(doc->table, want.table) << c.name;
    EXPECT_TRUE(report.decided.empty()) << c.name << ": " << report.policyLine();
  }
}

// Each class's value as the spec lists it (section 10's canonical names), written out
// here independently of the formats' tables.
TEST(ForeignFormats, EveryClassGetsTheValueTheSpecLists) {
  struct Expect {
    const ForeignFormat* format;
    std::vector<std::pair<std::string, int>> values;
  };
  const std::vector<Expect> all = {
      {&sslVisionFormat(),
       {{"green", 1},
        {"orange", 2},
        {"yellow", 3},
        {"blue", 4},
        {"pink", 5},
        {"cyan", 6},
        {"team_green", 7},
        {"white", 8},
        {"black", 9}}},
      {&nubotsLutFormat(),
       {{"white", 1},
        {"green", 2},
        {"shadow_object", 3},
        {"pink", 4},
        {"orange", 6},
        {"yellow", 8},
        {"blue", 9},
        {"shadow_blue", 10}}},
      {&nubotsYamlFormat(),
       {{"white", 'w'},
        {"green", 'g'},
        {"orange", 'o'},
        {"yellow", 'y'},
        {"cyan", 'c'},
        {"magenta", 'm'}}},
      {&runswiftFormat(),
       {{"orange", 0},
        {"blue", 1},
        {"yellow", 2},
        {"red", 4},
        {"green", 5},
        {"white", 6},
        {"black", 7},
        {"background", 8},
        {"body_part", 10}}},
      {&villaFormat(),
       {{"green", 1},
        {"white", 2},
        {"orange", 3},
        {"pink", 4},
        {"blue", 5},
        {"yellow", 6},
        {"robot_white", 7}}},
      {&naothFormat(),
       {{"orange", 1},
        {"yellow", 2},
        {"skyblue", 3},
        {"white", 4},
        {"red", 5},
        {"blue", 6},
        {"green", 7},
        {"black", 8},
        {"pink", 9},
        {"gray", 10}}},
      {&upennFormat(),
       {{"orange", 0x01},
        {"yellow", 0x02},
        {"blue", 0x04},
        {"green", 0x08},
        {"white", 0x10},
        {"pink", 0x20}}},
      {&nbitesFormat(),
       {{"white", 0x01},
        {"green", 0x02},
        {"blue", 0x04},
        {"yellow", 0x08},
        {"orange", 0x10},
        {"red", 0x20},
        {"navy", 0x40}}},
  };
  for (const Expect& e : all) {
    const ForeignSpec& spec = e.format->spec;
    for (const auto& [name, value] : e.values) {
      TableDocument doc{ClassSet::fromNames({name}).value(), ColorTable(), {}};
      for (int y = 24; y < 28; ++y)  // the whole SSL-Vision cell
        (void)doc.table.setCell(cellIndex(CellCoord{y, 30, 50}), 1);
      ConversionReport report;
      auto grid = exportForeign(spec, doc, {}, "t", report);
      ASSERT_TRUE(grid.ok()) << spec.name << " " << name << ": " << grid.error().message;
      const int scale = spec.bitsCr == 7 ? 2 : 1;
      const std::uint32_t at =
          spec.bitsY == 4 ? spec.index(6, 30, 50) : spec.index(25 * scale, 30 * scale, 50 * scale);
      EXPECT_EQ(grid->cells[at], value) << spec.name << " " << name;
      // And back: the value reads as the class of that name.
      ForeignGrid one{
          Bytes(static_cast<std::size_t>(spec.cellCount()), spec.bitmask ? 0 : spec.empty)};
      one.cells[at] = static_cast<std::uint8_t>(value);
      auto back = importForeign(spec, one, {}, "t", report);
      ASSERT_TRUE(back.ok()) << back.error().message;
      ASSERT_EQ(back->classes.size(), 1) << spec.name << " " << name;
      EXPECT_EQ(back->classes.at(0).name, name) << spec.name;
    }
  }
}

TEST(ForeignFormats, RandomTablesRoundTripExactlyThroughEveryFormat) {
  std::mt19937 rng(2026);
  for (const ForeignFormat* f : foreignFormats()) {
    for (int trial = 0; trial < 2; ++trial) {
      const TableDocument doc = randomTableFor(f->spec, rng);
      const std::string name =
          "t." + (f->extensions.empty() ? std::string("raw") : f->extensions.back());
      SaveOptions save;
      save.format = f->spec.name;
      ConversionReport report;
      const Bytes bytes = exported(name, doc, save, &report);
      EXPECT_TRUE(report.decided.empty()) << f->spec.name << ": " << report.policyLine();
      LoadOptions load;
      load.format = f->spec.name;
      ConversionReport back;
      load.report = &back;
      auto again = loaded(name, bytes, load);
      ASSERT_TRUE(again.ok()) << f->spec.name << ": " << again.error().message;
      EXPECT_TRUE(back.decided.empty()) << f->spec.name << ": " << back.policyLine();
      expectSameCellsByName(doc, again.value(), f->spec.name);
    }
  }
}

TEST(ForeignFormats, UpennKeepsAmbiguousSetsOfItsSixClasses) {
  std::mt19937 rng(5);
  TableDocument doc{
      ClassSet::fromNames({"orange", "yellow", "blue", "green", "white", "pink"}).value(),
      test::randomTable(rng, 6, true, 0.5),
      {}};
  SaveOptions save;
  save.format = "upenn";
  const Bytes bytes = exported("t.raw", doc, save);
  LoadOptions load;
  load.format = "upenn";
  auto back = loaded("t.raw", bytes, load);
  ASSERT_TRUE(back.ok()) << back.error().message;
  expectSameCellsByName(doc, back.value(), "upenn");
  std::size_t ambiguous = 0;
  for (std::uint32_t i = 0; i < static_cast<std::uint32_t>(kTableCells); ++i)
    ambiguous += isAmbiguous(back->table.cell(i));
  EXPECT_GT(ambiguous, 1000u);
}

TEST(ForeignFormats, OursTo128CubedAndBackGivesTheSameCells) {
  std::mt19937 rng(9);
  // Ambiguous sets survive the 128^3 bitmask format (Northern Bites) exactly.
  TableDocument doc{
      ClassSet::fromNames({"white", "green", "blue", "yellow", "orange", "red", "navy"}).value(),
      test::randomTable(rng, 7, true, 0.4),
      {}};
  const Bytes mtb = exported("t.mtb", doc);
  auto back = loaded("t.mtb", mtb);
  ASSERT_TRUE(back.ok()) << back.error().message;
  expectSameCellsByName(doc, back.value(), "mtb");
}

}  // namespace
}  // namespace ctab
