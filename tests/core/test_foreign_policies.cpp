// Other teams' formats: the lossy steps' policies and the cells each decided, class
// mapping by name, by class map and by --drop.
#include <gtest/gtest.h>

#include "foreign_test_support.h"
#include "formats/base64.h"

namespace ctab {
namespace {

using namespace test;  // the foreign-format helpers (foreign_test_support.h)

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

  // Issue 20: a two-two tie never loses the class to the empty levels (it went to the
  // lowest level, empty or not), whichever levels hold it; two classes tied go by the
  // priority list; the ties are counted in the line.
  for (int first : {0, 2}) {
    TableDocument half{ClassSet::fromNames({"orange", "yellow"}).value(), ColorTable(), {}};
    (void)half.table.setCell(cellIndex(CellCoord{first, 5, 5}), 1);
    (void)half.table.setCell(cellIndex(CellCoord{first + 1, 5, 5}), 1);
    ConversionReport tie;
    EXPECT_EQ(sslValue(half, YMergePolicy::Majority, {}, tie), 2) << first;  // Orange
    EXPECT_EQ(tie.policyLine(), "--y-merge majority decided 1 cell (1 tie)");
  }
  TableDocument two{ClassSet::fromNames({"orange", "yellow"}).value(), ColorTable(), {}};
  for (int y : {0, 1}) (void)two.table.setCell(cellIndex(CellCoord{y, 5, 5}), 1);
  for (int y : {2, 3}) (void)two.table.setCell(cellIndex(CellCoord{y, 5, 5}), 2);
  ConversionReport r6, r7;
  EXPECT_EQ(sslValue(two, YMergePolicy::Majority, {"yellow"}, r6), 3);  // Yellow first
  EXPECT_EQ(sslValue(two, YMergePolicy::Majority, {}, r7), 2);          // the table's order
  // Issue 30: any keeps the same tie rule (it gave the lowest level's class), counted.
  for (const bool yellowFirst : {true, false}) {
    ConversionReport any;
    const std::vector<std::string> priority =
        yellowFirst ? std::vector<std::string>{"yellow", "orange"} : std::vector<std::string>{};
    EXPECT_EQ(sslValue(two, YMergePolicy::Any, priority, any), yellowFirst ? 3 : 2);
    EXPECT_EQ(any.policyLine(), "--y-merge any decided 1 cell (1 tie)");
  }
  TableDocument reversed{ClassSet::fromNames({"orange", "yellow"}).value(), ColorTable(), {}};
  for (int y : {0, 1}) (void)reversed.table.setCell(cellIndex(CellCoord{y, 5, 5}), 2);
  for (int y : {2, 3}) (void)reversed.table.setCell(cellIndex(CellCoord{y, 5, 5}), 1);
  ConversionReport r8;
  EXPECT_EQ(sslValue(reversed, YMergePolicy::Any, {}, r8), 2);  // orange, though in the upper levels
}

// Issue 20: SSL-Vision's loader takes a LUT of just its 65,536 cells, and one whose
// unused second half holds junk; so does ctab, saying what it mended.
TEST(ForeignFormats, SslVisionLutsTheirLoaderTakesLoadWithAWarning) {
  auto xmlOf = [](const Bytes& buffer) {
    std::string text = "<VarXML><Var name=\"LUT Data\" type=\"blob\">";
    text += detail::encodeBase64(buffer, 72);
    text += "</Var></VarXML>";
    return Bytes(text.begin(), text.end());
  };
  Bytes cells(65536, 0);
  cells[sslVisionFormat().spec.index(6, 30, 50)] = 2;  // the spec's worked example
  for (const bool junk : {false, true}) {
    Bytes buffer = cells;
    if (junk) {
      buffer.resize(131072, 0);
      buffer[100000] = 7;
    }
    ConversionReport report;
    auto grid = sslVisionFormat().decode(xmlOf(buffer), "t.xml", sslVisionFormat().spec);
    ASSERT_TRUE(grid.ok()) << grid.error().message;
    EXPECT_EQ(grid->cells, cells);
    ASSERT_EQ(grid->warnings.size(), 1u);
    EXPECT_NE(grid->warnings[0].find(junk ? "1 byte of the LUT's unused second half is not zero"
                                          : "holds its 65536 cells without"),
              std::string::npos)
        << grid->warnings[0];
  }
  // Issue 30: its base64 decoding fills what fits in its buffer, so a LUT of any size
  // loads there: one byte short, one byte over, and so here, saying so.
  Bytes full(131072, 0);
  for (std::size_t i = 0; i < 65536; ++i) full[i] = std::uint8_t(1 + i % 5);
  const struct {
    std::size_t size;
    const char* warning;
  } sizes[] = {{65535, "holds 65535 bytes, 1 short of its 65536 cells; the last cell read as empty"},
               {131073, "holds 131073 bytes, 1 byte beyond SSL-Vision's 131072; ignored"},
               {65520, "holds 65520 bytes, 16 short of its 65536 cells; the last 16 cells"},
               {70000, "fewer than SSL-Vision's 131072 but all its cells"}};
  for (const auto& c : sizes) {
    Bytes buffer = full;
    buffer.resize(c.size, 9);
    auto grid = sslVisionFormat().decode(xmlOf(buffer), "t.xml", sslVisionFormat().spec);
    ASSERT_TRUE(grid.ok()) << c.size << ": " << grid.error().message;
    for (std::size_t i = 0; i < 65536; ++i)
      ASSERT_EQ(grid->cells[i], i < c.size ? full[i] : 0) << c.size << " bytes, cell " << i;
    ASSERT_GE(grid->warnings.size(), 1u) << c.size;
    EXPECT_NE(grid->warnings[0].find(c.warning), std::string::npos) << grid->warnings[0];
  }
  // Far short of its cells is damage: refused.
  auto refused = sslVisionFormat().decode(xmlOf(Bytes(65519, 0)), "t.xml", sslVisionFormat().spec);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message.find("the LUT holds 65519 bytes, far fewer than its 65536 cells"),
            std::string::npos)
      << refused.error().message;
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
  EXPECT_NE(report.warnings[0].find("skyblue, blue both become"), std::string::npos);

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
  // Issue 30: two such classes, and the fix offered for both.
  TableDocument two{ClassSet::fromNames({"orange", "black", "purple"}).value(), ColorTable(), {}};
  (void)two.table.setCell(5, 2);
  (void)two.table.setCell(6, 4);
  auto both = exportForeign(villaFormat().spec, two, {}, "t.col", r);
  ASSERT_FALSE(both.ok());
  EXPECT_NE(both.error().message.find("classes black, purple have no counterpart"), std::string::npos)
      << both.error().message;
  EXPECT_NE(both.error().message.find("leave them out with --drop black --drop purple"),
            std::string::npos)
      << both.error().message;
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

}  // namespace
}  // namespace ctab
