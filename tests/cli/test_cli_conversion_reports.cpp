// What ctab says while it reads and converts tables (issue 20): load warnings from
// every reading command, once; the names a .raw is given; one line per class that
// crosses a format boundary; messages that name the real cause.
#include <algorithm>
#include <gtest/gtest.h>
#include <sstream>

#include "ctab/formats/c64_format.h"
#include "ctab/table_io.h"

#include "cli_runner.h"

namespace ctab {
namespace {

using test::CliRun;
using test::ScratchDir;

std::size_t occurrences(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
    ++n;
  return n;
}

std::string source(const std::string& relative) {
  return std::string(CTAB_SOURCE_DIR) + "/" + relative;
}

// A B-Human table without its end marker: the robot loads it, and so does ctab.
std::string c64WithoutEndMarker(const ScratchDir& dir) {
  TableDocument doc{ClassSet::bhuman(), ColorTable(), {}};
  (void)doc.table.setCell(1000, 1);
  Bytes bytes = encodeC64(doc, "t.c64").value();
  bytes.resize(bytes.size() - 4);
  const std::string path = dir.file("nomark.c64");
  test::writeBytes(path, bytes);
  return path;
}

TEST(CliReports, EveryCommandThatReadsATablePrintsItsLoadWarningsOnce) {
  ScratchDir dir;
  const std::string table = c64WithoutEndMarker(dir);
  const std::string frame = source("sample_images/scene_001.png");
  const std::string warning = "the end marker after the 262144 cells is missing";
  const std::vector<std::vector<std::string>> commands = {
      {"info", table},
      {"convert", table, dir.file("o.ctab")},
      {"convert", table, dir.file("o.raw")},
      {"convert", table, dir.file("o.c64")},
      {"diff", table, table},
      {"segment", "--table", table, "--out", dir.file("seg"), frame},
      {"bench", "--table", table, "--rounds", "1", frame},
      {"eval", "--table", table, "--truth", source("sample_images/truth"), frame},
  };
  for (const auto& args : commands) {
    const CliRun r = test::runCtab(dir, args);
    EXPECT_LE(r.exitCode, 1) << args[0] << ": " << r.err;  // diff exits 1 or 0
    const std::size_t once = args[0] == "diff" ? 2 : 1;    // diff reads it twice
    EXPECT_EQ(occurrences(r.err, warning), once) << args[0] << " " << args.back() << ":\n" << r.err;
  }
}

TEST(CliReports, ARawTableSaysWhichNamesItWasGivenAndSpotsUpennBits) {
  ScratchDir dir;
  // A real-shaped UPennalizers table: the default table as our UPenn writer makes it
  // (0x08 the field, 0x10 white, 0x01 the ball).
  ASSERT_EQ(test::runCtab(dir, {"convert", "--format", "upenn", source("resources/default.ctab"),
                                dir.file("upenn.raw")})
                .exitCode,
            0);
  const Bytes upenn = readFileBytes(dir.file("upenn.raw")).value();
  const auto count = [](const Bytes& b, std::uint8_t bit) {
    return std::count_if(b.begin(), b.end(), [&](std::uint8_t v) { return v & bit; });
  };
  // Issue 30: the hint held only where the field had the most cells; in 16 of
  // UPennalizers' 20 tables white has more. Both kinds, and the field alone.
  Bytes moreWhite = upenn, moreField = upenn, fieldOnly = upenn;
  std::size_t kept = 0;
  for (auto& v : moreWhite)
    if (v == 0x08 && kept++ % 8 != 0) v = 0;
  for (auto& v : moreField)
    if (v == 0x10 && kept++ % 8 != 0) v = 0;
  for (auto& v : fieldOnly)
    if (v != 0x08) v = 0;
  ASSERT_GT(count(moreWhite, 0x10), count(moreWhite, 0x08));
  ASSERT_GT(count(moreField, 0x08), count(moreField, 0x10));
  for (const auto& [name, bytes] : {std::pair<const char*, const Bytes&>{"white.raw", moreWhite},
                                    {"field.raw", moreField},
                                    {"fieldonly.raw", fieldOnly}}) {
    test::writeBytes(dir.file(name), bytes);
    const CliRun r = test::runCtab(dir, {"convert", dir.file(name), dir.file("out.ctab")});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find("a .raw table names no classes; read with the default ones, bit 0 "
                         "first: orange, yellow, skyblue, red"),
              std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("look like an UPennalizers table's"), std::string::npos) << name << r.err;
    EXPECT_NE(r.err.find("--format upenn"), std::string::npos);
  }
  // Named, nothing is assumed.
  const CliRun named = test::runCtab(dir, {"convert", dir.file("white.raw"), dir.file("named.ctab"),
                                           "--classes", "a,b,c,field,e,pink"});
  ASSERT_EQ(named.exitCode, 0) << named.err;
  EXPECT_EQ(named.err.find("names no classes"), std::string::npos) << named.err;
  // Our own tables' bits are not taken for UPenn's: the default table, and one without
  // white (bit 6), where only 0x08's red and 0x10's blue could tell.
  ASSERT_EQ(test::runCtab(dir, {"convert", source("resources/default.ctab"), dir.file("ours.raw")})
                .exitCode,
            0);
  Bytes noWhite = readFileBytes(dir.file("ours.raw")).value();
  for (auto& v : noWhite)
    v = std::uint8_t(v & 0x3F);
  test::writeBytes(dir.file("nowhite.raw"), noWhite);
  for (const char* name : {"ours.raw", "nowhite.raw"}) {
    const CliRun ours = test::runCtab(dir, {"info", dir.file(name)});
    EXPECT_NE(ours.err.find("names no classes"), std::string::npos);
    EXPECT_EQ(ours.err.find("UPennalizers"), std::string::npos) << name << ours.err;
  }
}

TEST(CliReports, EveryClassThatCrossesAFormatIsOneLine) {
  ScratchDir dir;
  const CliRun r = test::runCtab(
      dir, {"convert", source("resources/default.ctab"), dir.file("t.lut"), "--drop", "skyblue"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("ctab: class red -> NUbots .lut's pink"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("ctab: class orange -> NUbots .lut's orange"), std::string::npos);
  EXPECT_NE(r.err.find("ctab: class skyblue left out"), std::string::npos);
  // NaoTH's value shows which of its blues a class became.
  TableDocument goal{ClassSet::bhuman(), ColorTable(), {}};
  (void)goal.table.setCell(500, static_cast<ClassBits>(1u << *goal.classes.indexOf("blue")));
  ASSERT_TRUE(saveTable(dir.file("goal.c64"), goal).ok());
  const CliRun naoth = test::runCtab(
      dir, {"convert", dir.file("goal.c64"), dir.file("naoth.c64"), "--out-format", "naoth"});
  ASSERT_EQ(naoth.exitCode, 0) << naoth.err;
  EXPECT_NE(naoth.err.find("ctab: class blue -> NaoTH colortable.c64's blue (6)"),
            std::string::npos)
      << naoth.err;
}

TEST(CliReports, MessagesNameTheRealCause) {
  ScratchDir dir;
  // A .c64 that is neither NaoTH's size nor B-Human's runs.
  test::writeBytes(dir.file("odd.c64"), Bytes(262000, 16));
  const CliRun odd = test::runCtab(dir, {"info", dir.file("odd.c64")});
  EXPECT_EQ(odd.exitCode, 2);
  EXPECT_NE(odd.err.find("neither B-Human's runs (the record at byte 0 has class value 16"),
            std::string::npos)
      << odd.err;
  EXPECT_NE(odd.err.find("nor a NaoTH table (it has 262000 bytes, not 262144)"), std::string::npos)
      << odd.err;
  // A class map line that takes the format's own class for another of ours.
  test::writeBytes(dir.file("map.txt"), Bytes{'b', 'l', 'u', 'e', ' ', '=', ' ', 'r', 'o', 'b', 'o',
                                              't', 'B', 'l', 'u', 'e', '\n'});
  const CliRun map =
      test::runCtab(dir, {"convert", source("resources/default.ctab"), dir.file("t.nnmc"),
                          "--class-map", dir.file("map.txt"), "--drop", "skyblue"});
  EXPECT_EQ(map.exitCode, 2);
  // Issue 30: a class name that names no class is refused, in a class map as in a flag.
  EXPECT_NE(map.err.find("map.txt: 'blue = robotBlue': the table has no class robotBlue (its "
                         "classes: orange, yellow, skyblue, red, blue, green, white)"),
            std::string::npos)
      << map.err;
  test::writeBytes(dir.file("typo.txt"),
                   Bytes{'b', 'l', 'u', 'u', ' ', '=', ' ', 'b', 'l', 'u', 'e', '\n'});
  const CliRun typo =
      test::runCtab(dir, {"convert", source("resources/default.ctab"), dir.file("t.nnmc"),
                          "--class-map", dir.file("typo.txt"), "--drop", "skyblue"});
  EXPECT_EQ(typo.exitCode, 2);
  EXPECT_NE(
      typo.err.find("typo.txt: 'bluu = blue': rUNSWift .nnmc has no class bluu (its classes: "),
      std::string::npos)
      << typo.err;
  // An unknown subcommand, named with the ones there are.
  const CliRun unknown = test::runCtab(dir, {"autocalibrate", "--samples", "x.json"});
  EXPECT_EQ(unknown.exitCode, 2);
  EXPECT_NE(unknown.err.find("unknown subcommand 'autocalibrate'"), std::string::npos)
      << unknown.err;
  EXPECT_NE(unknown.err.find("info, convert, segment"), std::string::npos) << unknown.err;
}

TEST(CliReports, InfoColumnsFitLongClassNames) {
  ScratchDir dir;
  ASSERT_EQ(test::runCtab(dir, {"convert", source("resources/default.ctab"), dir.file("long.ctab"),
                                "--classes", "orange,yellow,shadow_object,red,blue,green,white"})
                .exitCode,
            0);
  const CliRun r = test::runCtab(dir, {"info", dir.file("long.ctab")});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  // Every class row has its colour in the same column as the header's.
  std::istringstream lines(r.out);
  std::string line;
  std::size_t header = std::string::npos;
  int rows = 0;
  while (std::getline(lines, line)) {
    if (line.find("  bit  name") == 0) header = line.find("colour");
    if (header != std::string::npos && line.size() > header && line[header] == '#') ++rows;
  }
  ASSERT_NE(header, std::string::npos) << r.out;
  EXPECT_EQ(rows, 7) << r.out;
}

}  // namespace
}  // namespace ctab
