// Issue 30, items 1 and 3: what ctab convert says of its input and its options. A
// class name that names no class is refused (exit 2, the name and the classes there
// are), an option the chosen formats never consult is said to have no effect, and a
// .c64 neither format explains is refused in one line naming both readings.
#include <filesystem>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <random>

#include "ctab/file_io.h"
#include "ctab/table_io.h"

#include "cli_runner.h"

namespace ctab {
namespace {

using test::CliRun;
using test::ScratchDir;

const std::string kDefault = std::string(CTAB_SOURCE_DIR) + "/resources/default.ctab";

int lines(const std::string& text) {
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

TEST(CliConvertOptions, AClassNameThatNamesNoClassIsRefusedInEveryOption) {
  ScratchDir dir;
  for (const std::vector<std::string>& flag : {std::vector<std::string>{"--drop", "skyblu"},
                                               {"--priority", "purple"},
                                               {"--priority", "yellow,skyblu"}}) {
    for (const char* out : {"o.xml", "o.c64", "o.ctab"}) {
      std::vector<std::string> args{"convert", kDefault, dir.file(out)};
      args.insert(args.end(), flag.begin(), flag.end());
      const CliRun r = test::runCtab(dir, args);
      EXPECT_EQ(r.exitCode, 2) << flag[0] << " " << flag[1] << " -> " << out;
      const std::string name = flag[1].find(',') == std::string::npos ? flag[1] : "skyblu";
      EXPECT_NE(r.err.find(flag[0] + " " + name +
                           ": no such class (the table's classes: "
                           "orange, yellow, skyblue, red, blue, green, white"),
                std::string::npos)
          << r.err;
      EXPECT_EQ(lines(r.err), 1) << r.err;
      EXPECT_FALSE(std::filesystem::exists(dir.file(out)));
    }
  }
  // On import a format's own class names are good names to drop.
  ASSERT_EQ(
      test::runCtab(dir, {"convert", "--format", "naoth", kDefault, dir.file("n.c64")}).exitCode,
      0);
  const CliRun drop =
      test::runCtab(dir, {"convert", "--drop", "pink", dir.file("n.c64"), dir.file("n.ctab")});
  EXPECT_EQ(drop.exitCode, 0) << drop.err;
}

TEST(CliConvertOptions, OptionsTheFormatsNeverConsultAreSaidToHaveNoEffect) {
  ScratchDir dir;
  const CliRun ctab =
      test::runCtab(dir, {"convert", "--drop", "skyblue", "--priority", "yellow", "--ambiguous",
                          "none", "--y-merge", "any", kDefault, dir.file("o.ctab")});
  ASSERT_EQ(ctab.exitCode, 0) << ctab.err;
  for (const char* flag : {"--priority", "--ambiguous", "--drop", "--y-merge"})
    EXPECT_NE(ctab.err.find(std::string("ctab: warning: ") + flag + " has no effect"),
              std::string::npos)
        << flag << ": " << ctab.err;
  // The same options on an export that uses them: no such warning.
  const CliRun ssl =
      test::runCtab(dir, {"convert", "--drop", "skyblue", "--priority", "yellow", "--ambiguous",
                          "none", "--y-merge", "any", kDefault, dir.file("o.xml")});
  ASSERT_EQ(ssl.exitCode, 0) << ssl.err;
  EXPECT_EQ(ssl.err.find("has no effect"), std::string::npos) << ssl.err;
  // .c64 consults --priority but has one Y level per ours.
  const CliRun c64 =
      test::runCtab(dir, {"convert", "--y-merge", "any", kDefault, dir.file("o.c64")});
  EXPECT_NE(c64.err.find("--y-merge has no effect on"), std::string::npos) << c64.err;
  EXPECT_EQ(c64.err.find("--priority has no effect"), std::string::npos);
}

TEST(CliConvertOptions, AmbiguousPriorityOnAC64ResolvesByTheTablesOrder) {
  ScratchDir dir;
  // Unasked, a .c64 keeps the sets (B-Human's robot gives them no meaning) and says so.
  const CliRun kept =
      test::runCtab(dir, {"convert", "--drop", "skyblue", kDefault, dir.file("k.c64")});
  ASSERT_EQ(kept.exitCode, 0) << kept.err;
  EXPECT_NE(kept.err.find("cells hold ambiguous sets"), std::string::npos) << kept.err;
  // Asked for, they are resolved by the table's class order: none is left.
  const CliRun asked = test::runCtab(dir, {"convert", "--drop", "skyblue", "--ambiguous",
                                           "priority", kDefault, dir.file("p.c64")});
  ASSERT_EQ(asked.exitCode, 0) << asked.err;
  EXPECT_EQ(asked.err.find("ambiguous sets"), std::string::npos) << asked.err;
  EXPECT_NE(asked.out.find("--priority decided"), std::string::npos) << asked.out;
  const CliRun info = test::runCtab(dir, {"info", dir.file("p.c64")});
  EXPECT_NE(info.out.find("ambiguous: 0\n"), std::string::npos) << info.out;
  // As the same export with the table's order spelled out.
  const CliRun listed =
      test::runCtab(dir, {"convert", "--drop", "skyblue", "--priority",
                          "orange,yellow,red,blue,green,white", kDefault, dir.file("l.c64")});
  ASSERT_EQ(listed.exitCode, 0) << listed.err;
  EXPECT_EQ(readFileBytes(dir.file("p.c64")).value(), readFileBytes(dir.file("l.c64")).value());
}

TEST(CliConvertOptions, MergedClassesAreNotCalledExactAndInfoJsonListsLoadWarnings) {
  ScratchDir dir;
  // Skyblue and blue both become Villa's BLUE: no policy decided a cell, but it is not
  // exact either.
  TableDocument doc;
  (void)doc.table.setCell(10, ClassBits(1u << *doc.classes.indexOf("skyblue")));
  (void)doc.table.setCell(11, ClassBits(1u << *doc.classes.indexOf("blue")));
  ASSERT_TRUE(saveTable(dir.file("two.ctab"), doc).ok());
  const CliRun r = test::runCtab(dir, {"convert", dir.file("two.ctab"), dir.file("two.col")});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.out.find("exact"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("no policy decided any cell, but classes merged: skyblue, blue -> "),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.err.find("skyblue, blue both become"), std::string::npos) << r.err;
  // A load warning is in info's JSON as well as on stderr.
  ASSERT_EQ(test::runCtab(
                dir, {"convert", "--format", "naoth", "--drop", "skyblue",
                      std::string(CTAB_SOURCE_DIR) + "/resources/default.ctab", dir.file("n.c64")})
                .exitCode,
            0);
  Bytes cut = readFileBytes(dir.file("n.c64")).value();
  cut.pop_back();
  test::writeBytes(dir.file("cut.c64"), cut);
  const CliRun info = test::runCtab(dir, {"info", "--json", dir.file("cut.c64")});
  ASSERT_EQ(info.exitCode, 0) << info.err;
  const auto j = nlohmann::json::parse(info.out);
  ASSERT_EQ(j["warnings"].size(), 1u) << info.out;
  EXPECT_NE(j["warnings"][0].get<std::string>().find("1 byte short of NaoTH's 262144"),
            std::string::npos);
  EXPECT_NE(info.err.find("1 byte short of NaoTH's 262144"), std::string::npos);
}

TEST(CliConvertOptions, AC64NeitherFormatExplainsIsRefusedNamingBoth) {
  ScratchDir dir;
  std::mt19937 rng(2);
  Bytes noise(262143);
  for (auto& b : noise)
    b = std::uint8_t(rng());
  test::writeBytes(dir.file("noise.c64"), noise);
  const CliRun r = test::runCtab(dir, {"info", dir.file("noise.c64")});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("neither B-Human's runs ("), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("nor a NaoTH table ("), std::string::npos) << r.err;
}

}  // namespace
}  // namespace ctab
