// The ctab command line as scripts use it: exit codes, one-line errors, files.
#include <fstream>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sstream>

#include "ctab/formats/ctab_format.h"
#include "ctab/table_io.h"

#include "cli_runner.h"

namespace ctab {
namespace {

using test::ScratchDir;

using test::CliRun;

CliRun ctab(const ScratchDir& dir, const std::vector<std::string>& args) {
  return test::runCtab(dir, args);
}

int lineCount(const std::string& s) {
  return static_cast<int>(std::count(s.begin(), s.end(), '\n'));
}

std::string bhumanTable() {
  return (test::sharedDir() / "data/bhuman2009-nao/coltable.c64").string();
}

TEST(Cli, InfoOnBhumansTablePrintsItsRealCounts) {
  CTAB_REQUIRE_SHARED("data/bhuman2009-nao/coltable.c64");
  ScratchDir dir;
  const CliRun r = ctab(dir, {"info", bhumanTable()});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("B-Human .c64"), std::string::npos);
  EXPECT_NE(r.out.find("none: 257518"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("ambiguous: 0"), std::string::npos);
  EXPECT_NE(r.out.find("orange       #ff8000      1051"), std::string::npos) << r.out;

  const CliRun json = ctab(dir, {"info", "--json", bhumanTable()});
  ASSERT_EQ(json.exitCode, 0) << json.err;
  const auto j = nlohmann::json::parse(json.out);
  std::map<std::string, int> cells;
  for (const auto& c : j["classes"])
    cells[c["name"]] = c["cells"];
  EXPECT_EQ(cells["orange"], 1051);
  EXPECT_EQ(cells["yellow"], 683);
  EXPECT_EQ(cells["blue"], 707);
  EXPECT_EQ(cells["white"], 1126);
  EXPECT_EQ(cells["green"], 1059);
  EXPECT_EQ(j["none"], 257518);
}

TEST(Cli, ConvertRoundTripsThroughEveryFormat) {
  ScratchDir dir;
  std::mt19937 rng(4);
  // B-Human's classes: .c64 maps classes by name into its enum.
  TableDocument doc{ClassSet::bhuman(), test::randomTable(rng, 7, true), {{"venue", "hall 3"}}};
  ASSERT_TRUE(saveTable(dir.file("start.ctab"), doc).ok());
  const std::string names = "orange,yellow,blue,white,green,black,red,robotBlue";
  ASSERT_EQ(ctab(dir, {"convert", dir.file("start.ctab"), dir.file("a.c64")}).exitCode, 0);
  ASSERT_EQ(ctab(dir, {"convert", dir.file("a.c64"), dir.file("b.raw")}).exitCode, 0);
  const CliRun last =
      ctab(dir, {"convert", dir.file("b.raw"), dir.file("c.ctab"), "--classes", names});
  ASSERT_EQ(last.exitCode, 0) << last.err;
  auto back = loadTable(dir.file("c.ctab"));
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back->table, doc.table);
  EXPECT_EQ(back->classes, doc.classes);
  EXPECT_TRUE(back->metadata.count("created"));  // stamped on conversion

  const CliRun info = ctab(dir, {"info", dir.file("c.ctab")});
  EXPECT_EQ(info.exitCode, 0);
  EXPECT_NE(info.out.find("created: 20"), std::string::npos) << info.out;
}

TEST(Cli, ConvertToOtherTeamsFormatsReportsEachPolicyInOneLine) {
  ScratchDir dir;
  TableDocument doc{ClassSet::fromNames({"orange", "red", "white"}).value(), ColorTable(), {}};
  (void)doc.table.setCell(100, 0b011);  // orange|red: no code in Villa's format
  (void)doc.table.setCell(200, 0b100);
  ASSERT_TRUE(saveTable(dir.file("t.ctab"), doc).ok());
  const CliRun villa =
      ctab(dir, {"convert", dir.file("t.ctab"), dir.file("t.col"), "--priority", "red"});
  ASSERT_EQ(villa.exitCode, 0) << villa.err;
  EXPECT_EQ(villa.out,
            dir.file("t.ctab") + " -> " + dir.file("t.col") + ": --priority decided 1 cell\n");
  // Read back: red went to Villa's PINK, which imports as pink.
  const CliRun back = ctab(dir, {"convert", dir.file("t.col"), dir.file("back.ctab")});
  ASSERT_EQ(back.exitCode, 0) << back.err;
  EXPECT_NE(back.out.find("exact, no policy decided any cell"), std::string::npos) << back.out;
  auto read = loadTable(dir.file("back.ctab"));
  ASSERT_TRUE(read.ok());
  EXPECT_EQ(read->classes.describe(read->table.cell(100)), "pink");

  // A class map file renames on the way in; --drop leaves a class out.
  std::ofstream(dir.file("map.txt")) << "# theirs = ours\nPINK = red\n";
  const CliRun mapped = ctab(dir, {"convert", "--drop", "WHITE", dir.file("t.col"),
                                   dir.file("m.ctab"), "--class-map", dir.file("map.txt")});
  ASSERT_EQ(mapped.exitCode, 0) << mapped.err;
  auto m = loadTable(dir.file("m.ctab"));
  ASSERT_TRUE(m.ok());
  EXPECT_EQ(m->classes.describe(m->table.cell(100)), "red");
  EXPECT_EQ(m->table.cell(200), 0);

  // The 262,144-byte layouts are told apart by --format.
  ASSERT_EQ(
      ctab(dir, {"convert", dir.file("t.ctab"), dir.file("u.raw"), "--format", "upenn"}).exitCode,
      0);
  const CliRun asUpenn =
      ctab(dir, {"convert", dir.file("u.raw"), dir.file("u.ctab"), "--format", "upenn"});
  ASSERT_EQ(asUpenn.exitCode, 0) << asUpenn.err;
  auto u = loadTable(dir.file("u.ctab"));
  ASSERT_TRUE(u.ok());
  EXPECT_EQ(u->classes.describe(u->table.cell(100)), "orange|pink");  // a bitmask keeps the set

  const CliRun unknown =
      ctab(dir, {"convert", dir.file("t.ctab"), dir.file("x.raw"), "--format", "nope"});
  EXPECT_EQ(unknown.exitCode, 2);
  EXPECT_EQ(lineCount(unknown.err), 1) << unknown.err;
  EXPECT_NE(unknown.err.find("--format nope: unknown format"), std::string::npos) << unknown.err;
  std::ofstream(dir.file("bad.txt")) << "no equals sign\n";
  const CliRun badMap = ctab(
      dir, {"convert", dir.file("t.col"), dir.file("y.ctab"), "--class-map", dir.file("bad.txt")});
  EXPECT_EQ(badMap.exitCode, 2);
  EXPECT_NE(badMap.err.find(dir.file("bad.txt") + ": line 1"), std::string::npos) << badMap.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("y.ctab")));
}

TEST(Cli, TableSetsAreListedAndOneIsPickedByName) {
  ScratchDir dir;
  TableSet set;
  set.classes = ClassSet::fromNames({"orange", "green"}).value();
  NamedTable top{"top", ColorTable(), {{"camera", "top"}}};
  (void)top.table.setCell(100, 1);
  (void)top.table.setCell(101, 1);
  NamedTable bottom{"bottom", ColorTable(), {}};
  (void)bottom.table.setCell(7, 2);
  set.tables = {top, bottom};
  ASSERT_TRUE(saveTableSet(dir.file("robot.ctab"), set).ok());

  const CliRun info = ctab(dir, {"info", dir.file("robot.ctab")});
  ASSERT_EQ(info.exitCode, 0) << info.err;
  EXPECT_NE(info.out.find("tables: 2"), std::string::npos) << info.out;
  EXPECT_NE(info.out.find("top                     2 classified cells  (below)"), std::string::npos)
      << info.out;
  EXPECT_NE(info.out.find("bottom                  1 classified cells"), std::string::npos);
  const CliRun json = ctab(dir, {"info", "--json", "--table", "bottom", dir.file("robot.ctab")});
  ASSERT_EQ(json.exitCode, 0) << json.err;
  const auto j = nlohmann::json::parse(json.out);
  EXPECT_EQ(j["tables"].size(), 2u);
  EXPECT_EQ(j["tables"][1]["name"], "bottom");
  EXPECT_EQ(j["none"], kTableCells - 1);

  // convert --table picks one; .ctab to .ctab without it keeps the set.
  ASSERT_EQ(ctab(dir, {"convert", dir.file("robot.ctab"), dir.file("b.ctab"), "--table", "bottom"})
                .exitCode,
            0);
  auto b = loadTable(dir.file("b.ctab"));
  ASSERT_TRUE(b.ok());
  EXPECT_EQ(b->table, bottom.table);
  ASSERT_EQ(ctab(dir, {"convert", dir.file("robot.ctab"), dir.file("copy.ctab")}).exitCode, 0);
  auto copy = loadTableSet(dir.file("copy.ctab"));
  ASSERT_TRUE(copy.ok());
  EXPECT_EQ(copy->names(), "top, bottom");

  // segment --table FILE:NAME.
  const CliRun seg =
      ctab(dir, {"segment", "--table", dir.file("robot.ctab") + ":bottom", "--out", dir.file("out"),
                 std::string(CTAB_SOURCE_DIR) + "/sample_images/scene_001.png"});
  EXPECT_EQ(seg.exitCode, 0) << seg.err;
  const CliRun missing =
      ctab(dir, {"segment", "--table", dir.file("robot.ctab") + ":side", "--out", dir.file("out2"),
                 std::string(CTAB_SOURCE_DIR) + "/sample_images/scene_001.png"});
  EXPECT_EQ(missing.exitCode, 2);
  EXPECT_EQ(lineCount(missing.err), 1) << missing.err;
  EXPECT_NE(missing.err.find("has no table 'side' (its tables: top, bottom)"), std::string::npos)
      << missing.err;
}

TEST(Cli, ConvertWarnsAboutWhatTheTargetFormatCannotKeep) {
  ScratchDir dir;
  TableDocument doc;
  doc.table.paint(Ycbcr{100, 100, 100}, 2, PaintOp::Add, 1);
  doc.table.paint(Ycbcr{140, 100, 100}, 0, PaintOp::Add, 1);  // not a rectangle at its level
  doc.table.paint(Ycbcr{102, 120, 100}, 0, PaintOp::Add, 1);
  ASSERT_TRUE(saveTable(dir.file("t.ctab"), doc).ok());
  const CliRun r = ctab(dir, {"convert", dir.file("t.ctab"), dir.file("t.cdt")});
  EXPECT_EQ(r.exitCode, 0);
  EXPECT_NE(r.err.find("warning"), std::string::npos);
  EXPECT_NE(r.err.find("cells differ"), std::string::npos);
}

TEST(Cli, DiffCountsChangedCellsPerClassAndExitsLikeDiff) {
  ScratchDir dir;
  TableDocument doc;
  doc.table.paint(Ycbcr{100, 100, 100}, 1, PaintOp::Add, 1);  // 27 orange cells
  ASSERT_TRUE(saveTable(dir.file("a.ctab"), doc).ok());
  ASSERT_TRUE(saveTable(dir.file("same.c64"), doc).ok());
  doc.table.paint(Ycbcr{100, 100, 100}, 0, PaintOp::SetExclusive, 8);  // one cell orange -> red
  doc.table.paint(Ycbcr{200, 20, 20}, 0, PaintOp::Add, 2);             // one new yellow cell
  ASSERT_TRUE(saveTable(dir.file("b.ctab"), doc).ok());
  const CliRun same = ctab(dir, {"diff", dir.file("a.ctab"), dir.file("a.ctab")});
  EXPECT_EQ(same.exitCode, 0) << same.err;
  EXPECT_NE(same.out.find("0 of 262144 cells differ"), std::string::npos);
  const CliRun differ = ctab(dir, {"diff", "--json", dir.file("a.ctab"), dir.file("b.ctab")});
  EXPECT_EQ(differ.exitCode, 1) << differ.err;
  const auto j = nlohmann::json::parse(differ.out);
  EXPECT_EQ(j["changed_cells"], 2);
  EXPECT_EQ(j["classes"][0]["lost"], 1);    // orange
  EXPECT_EQ(j["classes"][1]["gained"], 1);  // yellow
  EXPECT_EQ(j["classes"][3]["gained"], 1);  // red
  // Same cells but B-Human's class names: the tables differ in their classes.
  EXPECT_EQ(ctab(dir, {"diff", dir.file("a.ctab"), dir.file("same.c64")}).exitCode, 1);
  EXPECT_EQ(ctab(dir, {"diff", dir.file("a.ctab"), dir.file("none.ctab")}).exitCode, 2);
}

TEST(Cli, HelpOnEveryCommandExitsZero) {
  ScratchDir dir;
  for (const std::vector<std::string>& args : {std::vector<std::string>{"--help"},
                                               {"info", "--help"},
                                               {"convert", "--help"},
                                               {"segment", "--help"},
                                               {"bench", "--help"}}) {
    const CliRun r = ctab(dir, args);
    EXPECT_EQ(r.exitCode, 0) << args[0];
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << r.out;
  }
  EXPECT_NE(ctab(dir, {"convert", "--help"}).out.find("--classes"), std::string::npos);
}

TEST(Cli, BadUsageExitsTwoWithOneLine) {
  ScratchDir dir;
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{},
        {"frobnicate"},
        {"info"},
        {"convert", "a.ctab"},
        {"info", "a.ctab", "--bogus"},
        {"convert", "a.c64", "b.ctab", "--classes", "a,a"}}) {
    const CliRun r = ctab(dir, args);
    EXPECT_EQ(r.exitCode, 2) << (args.empty() ? "(none)" : args[0]);
    EXPECT_EQ(lineCount(r.err), 1) << r.err;
  }
}

struct BadFile {
  const char* name;
  Bytes bytes;
  const char* expected;
};

TEST(Cli, BadInputExitsTwoNamesTheFileAndLeavesNoOutput) {
  ScratchDir dir;
  const Bytes good = [] {
    TableDocument doc;
    doc.table.setCell(3, 1);
    return encodeCtab(doc);
  }();
  Bytes damaged = good;
  damaged[30] ^= 1;
  Bytes newer = good;
  newer[8] = 9;
  std::vector<BadFile> files = {
      {"empty.ctab", {}, "file is empty"},
      {"magic.ctab", Bytes{'h', 'e', 'l', 'l', 'o', '\n'}, "wrong magic number"},
      {"short.ctab", Bytes(good.begin(), good.begin() + 40), "truncated"},
      {"crc.ctab", damaged, "CRC-32 mismatch"},
      {"newer.ctab", newer, "is newer than this program reads"},
      {"short.c64", Bytes{1, 0, 0}, "neither B-Human's runs (its runs end after 0 of 262144 cells)"},
      {"value.c64", Bytes{1, 0, 0, 0, 9, 0, 0, 0, 0}, "class value 9, which B-Human's format does not define"},
      {"short.raw", Bytes(100, 0), "exactly 262144"},
      {"bad.cdt", Bytes{'x', '\n'}, "not a colour detection table"},
  };
  for (const BadFile& f : files) {
    test::writeBytes(dir.file(f.name), f.bytes);
    for (const char* command : {"info", "convert"}) {
      std::vector<std::string> args = {command, dir.file(f.name)};
      if (std::string(command) == "convert") args.push_back(dir.file("out.ctab"));
      const CliRun r = ctab(dir, args);
      EXPECT_EQ(r.exitCode, 2) << f.name;
      EXPECT_EQ(lineCount(r.err), 1) << r.err;
      EXPECT_NE(r.err.find(dir.file(f.name) + ":"), std::string::npos) << r.err;
      EXPECT_NE(r.err.find(f.expected), std::string::npos) << f.name << ": " << r.err;
      EXPECT_FALSE(std::filesystem::exists(dir.file("out.ctab"))) << f.name;
    }
  }
  std::filesystem::create_directory(dir.file("folder.ctab"));
  for (const char* path : {"missing.ctab", "folder.ctab"}) {
    const CliRun r = ctab(dir, {"convert", dir.file(path), dir.file("out.ctab")});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find(dir.file(path)), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir.file("out.ctab")));
  }
  const CliRun unknownOut = ctab(dir, {"convert", dir.file("missing.ctab"), dir.file("out.txt")});
  EXPECT_EQ(unknownOut.exitCode, 2);
  EXPECT_NE(unknownOut.err.find("out.txt: unknown table format"), std::string::npos);
}

}  // namespace
}  // namespace ctab
