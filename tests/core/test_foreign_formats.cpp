// Other teams' formats (../shared/spec/foreign-formats.md): the spec's worked example
// (the single orange cell Y=100, Cb=120, Cr=200) byte for byte both ways, round trips
// of random tables, the lossy steps' policies and counts, class mapping, and damage.
#include <bzlib.h>
#include <gtest/gtest.h>
#include <random>

#include "ctab/formats/foreign_formats.h"
#include "ctab/table_io.h"

#include "class_names.h"
#include "test_support.h"

namespace ctab {
namespace {

using test::classNamesOf;
using test::ScratchDir;

constexpr std::uint32_t kOrangeCell = 104370;  // (25, 30, 50)

TableDocument oneOrangeCell() {
  TableDocument doc{ClassSet::fromNames({"orange"}).value(), ColorTable(), {}};
  (void)doc.table.setCell(kOrangeCell, 1);
  return doc;
}

// The bytes an export wrote, exported through the public save.
Bytes exported(const std::string& name, const TableDocument& doc, const SaveOptions& options = {},
               ConversionReport* report = nullptr) {
  ScratchDir dir;
  const std::string path = dir.file(name);
  SaveOptions o = options;
  o.report = report;
  auto saved = saveTable(path, doc, o);
  EXPECT_TRUE(saved.ok()) << saved.error().message;
  return readFileBytes(path).value();
}

// Every offset of `bytes` whose value is not `background`.
std::vector<std::pair<std::size_t, int>> differing(const Bytes& bytes, int background) {
  std::vector<std::pair<std::size_t, int>> out;
  for (std::size_t i = 0; i < bytes.size(); ++i)
    if (bytes[i] != background) out.emplace_back(i, bytes[i]);
  return out;
}

Result<TableDocument> loaded(const std::string& name, const Bytes& bytes,
                             LoadOptions options = {}) {
  ScratchDir dir;
  test::writeBytes(dir.file(name), bytes);
  return loadTable(dir.file(name), options);
}

// The spec's eight sub-cells of the Studio cell in a 128^3 grid.
std::vector<std::pair<std::size_t, int>> subCells(std::vector<std::size_t> offsets, int value) {
  std::vector<std::pair<std::size_t, int>> out;
  for (std::size_t o : offsets)
    out.emplace_back(o, value);
  return out;
}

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
  const std::string open = "<Var name=\"LUT Data\" type=\"blob\">";
  const auto begin = text.find(open) + open.size();
  const auto end = text.find("</Var>");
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

// A random table over classes the format has, in ambiguous sets only where it can
// store them, constant over the cells its grid cannot tell apart.
TableDocument randomTableFor(const ForeignSpec& spec, std::mt19937& rng) {
  std::vector<std::string> names;
  for (const ForeignClass& c : spec.classes)
    if (names.size() < 8) names.push_back(c.ours.front());
  TableDocument doc{ClassSet::fromNames(names).value(), ColorTable(), {}};
  std::vector<ClassBits> allowed;  // cell values the format stores exactly
  const int n = static_cast<int>(names.size());
  if (spec.bitmask) {
    for (int v = 1; v < (1 << n); ++v)
      allowed.push_back(static_cast<ClassBits>(v));
  } else {
    for (const ForeignValue& fv : spec.values) {
      ClassBits bits = 0;
      bool fits = true;
      for (int c : fv.classes) {
        fits &= c < n;
        if (c < n) bits = static_cast<ClassBits>(bits | (1u << c));
      }
      if (fits) allowed.push_back(bits);
    }
  }
  std::uniform_int_distribution<std::size_t> pick(0, allowed.size() - 1);
  std::uniform_real_distribution<double> unit(0, 1);
  const int yStep = spec.bitsY < 6 ? 1 << (6 - spec.bitsY) : 1;
  std::vector<ClassBits> cells(kTableCells, 0);
  for (int y = 0; y < kTableSide; y += yStep)
    for (int cb = 0; cb < kTableSide; ++cb)
      for (int cr = 0; cr < kTableSide; ++cr) {
        const ClassBits v = unit(rng) < 0.3 ? allowed[pick(rng)] : ClassBits{0};
        for (int k = 0; k < yStep; ++k)
          cells[cellIndex(CellCoord{y + k, cb, cr})] = v;
      }
  doc.table = ColorTable(std::move(cells));
  return doc;
}

// Equal cells by class names, whatever bits the names sit on.
void expectSameCellsByName(const TableDocument& a, const TableDocument& b,
                           const std::string& what) {
  std::size_t wrong = 0;
  for (std::uint32_t i = 0; i < static_cast<std::uint32_t>(kTableCells); ++i)
    if (classNamesOf(a.table.cell(i), a.classes) != classNamesOf(b.table.cell(i), b.classes))
      ++wrong;
  EXPECT_EQ(wrong, 0u) << what;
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

// Our cell (25, 30, 50) from eight NUbots sub-cells: five orange, three yellow.
Bytes nubotsDisagreeing() {
  Bytes lut(2097152, 0);
  const std::size_t subs[] = {826980, 826981, 827108, 827109, 843364, 843365, 843492, 843493};
  for (int i = 0; i < 8; ++i)
    lut[subs[i]] = i < 5 ? 6 : 8;
  return lut;
}

TEST(ForeignFormats, ImportMergesDisagreeingSubCellsByTheChosenPolicyAndCountsThem) {
  LoadOptions unionMerge;
  ConversionReport report;
  unionMerge.report = &report;
  auto u = loaded("a.lut", nubotsDisagreeing(), unionMerge);
  ASSERT_TRUE(u.ok()) << u.error().message;
  EXPECT_EQ(classNamesOf(u->table.cell(kOrangeCell), u->classes),
            (std::set<std::string>{"orange", "yellow"}));
  EXPECT_EQ(report.policyLine(), "--merge union decided 1 cell");

  LoadOptions majority;
  ConversionReport report2;
  majority.import.merge = MergePolicy::Majority;
  majority.report = &report2;
  auto m = loaded("a.lut", nubotsDisagreeing(), majority);
  ASSERT_TRUE(m.ok());
  EXPECT_EQ(classNamesOf(m->table.cell(kOrangeCell), m->classes),
            (std::set<std::string>{"orange"}));
  EXPECT_EQ(report2.policyLine(), "--merge majority decided 1 cell");
}

TEST(ForeignFormats, AmbiguousSetsBecomeDedicatedCodesOrFollowThePriority) {
  TableDocument doc{ClassSet::fromNames({"orange", "red", "yellow"}).value(), ColorTable(), {}};
  (void)doc.table.setCell(1, 0b011);  // orange|red
  (void)doc.table.setCell(2, 0b101);  // orange|yellow
  (void)doc.table.setCell(3, 0b110);  // red|yellow: no code anywhere
  // NUbots: pink_orange (5) and yellow_orange (7) have codes; red|yellow does not.
  ConversionReport report;
  const Bytes lut = exported("t.lut", doc, {}, &report);
  auto at = [](const Bytes& b, std::uint32_t ours) {
    const CellCoord c = cellCoord(ours);
    return b[static_cast<std::size_t>(((2 * c.y) << 14) | ((2 * c.cb) << 7) | (2 * c.cr))];
  };
  EXPECT_EQ(at(lut, 1), 5);
  EXPECT_EQ(at(lut, 2), 7);
  EXPECT_EQ(at(lut, 3), 4);  // the table's order: red before yellow; red is NUbots' pink
  EXPECT_EQ(report.policyLine(), "--priority decided 1 cell");

  SaveOptions yellowFirst;
  yellowFirst.exportOptions.priority = {"yellow"};
  EXPECT_EQ(at(exported("t.lut", doc, yellowFirst), 3), 8);
  // Villa has no pairs: every set is decided.
  ConversionReport villaReport;
  const Bytes col = exported("t.col", doc, yellowFirst, &villaReport);
  EXPECT_EQ(at(col, 1), 3);  // orange
  EXPECT_EQ(at(col, 2), 6);  // yellow first
  EXPECT_EQ(villaReport.policyLine(), "--priority decided 3 cells");
  SaveOptions none;
  none.exportOptions.ambiguous = AmbiguousPolicy::None;
  ConversionReport noneReport;
  const Bytes cleared = exported("t.col", doc, none, &noneReport);
  EXPECT_EQ(at(cleared, 1), 0);
  EXPECT_EQ(noneReport.policyLine(), "--ambiguous none decided 3 cells");
}

TEST(ForeignFormats, SslVisionExportMergesYLevelsByTheChosenPolicy) {
  // One SSL cell over our Y levels 0-3: orange, orange, yellow, none.
  TableDocument doc{ClassSet::fromNames({"orange", "yellow"}).value(), ColorTable(), {}};
  (void)doc.table.setCell(cellIndex(CellCoord{0, 5, 5}), 1);
  (void)doc.table.setCell(cellIndex(CellCoord{1, 5, 5}), 1);
  (void)doc.table.setCell(cellIndex(CellCoord{2, 5, 5}), 2);
  auto sslValue = [](const TableDocument& d, YMergePolicy policy, std::vector<std::string> priority,
                     ConversionReport& report) {
    ExportOptions o;
    o.yMerge = policy;
    o.priority = std::move(priority);
    auto grid = exportForeign(sslVisionFormat().spec, d, o, "t.xml", report);
    EXPECT_TRUE(grid.ok());
    return grid->cells[sslVisionFormat().spec.index(0, 5, 5)];
  };
  ConversionReport r1, r2, r3;
  EXPECT_EQ(sslValue(doc, YMergePolicy::Majority, {}, r1), 2);          // Orange
  EXPECT_EQ(sslValue(doc, YMergePolicy::Priority, {"yellow"}, r2), 3);  // Yellow
  EXPECT_EQ(sslValue(doc, YMergePolicy::Any, {}, r3), 2);
  EXPECT_EQ(r1.policyLine(), "--y-merge majority decided 1 cell");
  // A lone class in one of four levels: majority drops it, any keeps it.
  TableDocument lone{ClassSet::fromNames({"orange"}).value(), ColorTable(), {}};
  (void)lone.table.setCell(cellIndex(CellCoord{3, 5, 5}), 1);
  ConversionReport r4, r5;
  EXPECT_EQ(sslValue(lone, YMergePolicy::Majority, {}, r4), 0);
  EXPECT_EQ(sslValue(lone, YMergePolicy::Any, {}, r5), 2);
}

TEST(ForeignFormats, ClassesMapByNameByClassMapOrAreDropped) {
  // Our default classes in Villa's: skyblue and blue both become BLUE (with a warning),
  // red becomes PINK.
  TableDocument doc;
  (void)doc.table.setCell(10, 1u << *doc.classes.indexOf("skyblue"));
  (void)doc.table.setCell(11, 1u << *doc.classes.indexOf("blue"));
  (void)doc.table.setCell(12, 1u << *doc.classes.indexOf("red"));
  ConversionReport report;
  auto grid = exportForeign(villaFormat().spec, doc, {}, "t.col", report);
  ASSERT_TRUE(grid.ok()) << grid.error().message;
  ASSERT_EQ(report.warnings.size(), 1u);
  EXPECT_NE(report.warnings[0].find("skyblue, blue all become"), std::string::npos);

  // A class with no counterpart is refused by name, unless mapped or dropped.
  TableDocument black{ClassSet::fromNames({"orange", "black"}).value(), ColorTable(), {}};
  (void)black.table.setCell(5, 2);
  ConversionReport r;
  auto refused = exportForeign(villaFormat().spec, black, {}, "t.col", r);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().message.rfind("t.col: class black has no counterpart", 0), 0u)
      << refused.error().message;
  ExportOptions dropped;
  dropped.mapping.drop = {"black"};
  EXPECT_TRUE(exportForeign(villaFormat().spec, black, dropped, "t.col", r).ok());
  auto map =
      parseClassMap("# Villa's robot white is our black here\nROBOT_WHITE = black\n", "m.txt");
  ASSERT_TRUE(map.ok()) << map.error().message;
  ExportOptions mapped;
  mapped.mapping = map.value();
  auto viaMap = exportForeign(villaFormat().spec, black, mapped, "t.col", r);
  ASSERT_TRUE(viaMap.ok());
  EXPECT_EQ(viaMap->cells[villaFormat().spec.index(0, 0, 10)], 7);  // our cell 5 = (0,0,5)

  // On import the same file maps their class to ours.
  ForeignGrid robotWhite{Bytes(2097152, 0)};
  robotWhite.cells[7] = 7;
  ConversionReport ri;
  ImportOptions in;
  in.mapping = map.value();
  auto imported = importForeign(villaFormat().spec, robotWhite, in, "t.col", ri);
  ASSERT_TRUE(imported.ok()) << imported.error().message;
  EXPECT_EQ(imported->classes.at(0).name, "black");

  EXPECT_FALSE(parseClassMap("orange\n", "m.txt").ok());
  EXPECT_EQ(parseClassMap("a = b|c\n", "m.txt").error().message.rfind("m.txt: line 1", 0), 0u);
}

TEST(ForeignFormats, MoreThanEightClassesAreNamedAndCanBeDropped) {
  // NaoTH has ten real classes: a file using all of them does not fit.
  Bytes c64(262144, 0);
  for (int v = 1; v <= 10; ++v)
    c64[static_cast<std::size_t>(v) * 1000] = static_cast<std::uint8_t>(v);
  auto tooMany = loaded("colortable.c64", c64);
  ASSERT_FALSE(tooMany.ok());
  const std::string& m = tooMany.error().message;
  EXPECT_NE(m.find("10 classes occur (orange, yellow, skyblue, white, red, blue, green, black, "
                   "pink, gray)"),
            std::string::npos)
      << m;
  LoadOptions drop;
  drop.import.mapping.drop = {"gray", "pink"};
  auto fits = loaded("colortable.c64", c64, drop);
  ASSERT_TRUE(fits.ok()) << fits.error().message;
  EXPECT_EQ(fits->classes.size(), 8);
  EXPECT_EQ(fits->table.cell(9000), 0);  // pink dropped
  // Or mapped together: skyblue and blue as one class.
  LoadOptions merged;
  merged.import.mapping.pairs = {{"skyblue", "blue"}, {"gray", "black"}};
  auto together = loaded("colortable.c64", c64, merged);
  ASSERT_TRUE(together.ok()) << together.error().message;
  EXPECT_EQ(together->classes.size(), 8);
  EXPECT_EQ(together->table.cell(3000), together->table.cell(6000));
}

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
      Bytes b = good;
      const int edits = 1 + static_cast<int>(rng() % 4);
      for (int e = 0; e < edits && !b.empty(); ++e) {
        const std::size_t at = rng() % b.size();
        switch (rng() % 3) {
          case 0:
            b[at] = static_cast<std::uint8_t>(rng());
            break;
          case 1:
            b.insert(b.begin() + static_cast<long>(at), static_cast<std::uint8_t>(rng()));
            break;
          default:
            b.resize(at);
            break;
        }
      }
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
