// Saves that fail and saves that are killed, with the editor as a child process:
// a full disk (RLIMIT_FSIZE) and a read-only folder are reported, the work stays
// unsaved and the old file stays as it was; a save killed with SIGKILL at random
// moments always leaves the old file or the new one, whole.
#include <chrono>
#include <filesystem>
#include <gtest/gtest.h>
#include <random>
#include <sys/stat.h>
#include <thread>

#include "ctab/file_io.h"
#include "ctab/table_io.h"

#include "cli/cli_runner.h"
#include "ui/child_process.h"

namespace ctab::test {
namespace {

namespace fs = std::filesystem;

const std::string kFrame = std::string(CTAB_SOURCE_DIR) + "/sample_images/scene_001.png";

std::string environmentFor(const ScratchDir& dir) {
  return "XDG_DATA_HOME=" + dir.file("data") + " XDG_CONFIG_HOME=" + dir.file("config") +
         " QT_QPA_PLATFORM=offscreen";
}

Bytes bytesOf(const std::string& path) {
  auto bytes = readFileBytes(path);
  return bytes ? bytes.value() : Bytes{};
}

std::vector<std::string> filesIn(const fs::path& folder) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(folder))
    names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::string errorLines(const std::string& out) {
  std::string lines;
  std::size_t at = 0;
  while ((at = out.find("error: ", at)) != std::string::npos) {
    const std::size_t end = out.find('\n', at);
    lines += out.substr(at, end - at) + "\n";
    at = end;
  }
  return lines;
}

TEST(StudioSaves, AFullDiskFailsTheSaveSaysSoAndKeepsTheOldFileAndTheWork) {
  ScratchDir dir;
  fs::create_directories(dir.file("work"));
  const std::string table = dir.file("work/table.ctab");
  fs::copy_file(std::string(CTAB_SOURCE_DIR) + "/resources/default.ctab", table);
  const Bytes before = bytesOf(table);
  // Fewer bytes than any table of these cells: the write stops part way.
  const std::string limit = std::to_string(before.size() / 2);
  auto r = runProgram(CTAB_SAVE_HELPER, dir, {"save", table, kFrame, "--fsize", limit},
                      environmentFor(dir));
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
  const std::string errors = errorLines(r.out);
  EXPECT_NE(errors.find(table), std::string::npos) << "the error names the file: " << r.out;
  EXPECT_NE(errors.find("File too large"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("modified=1"), std::string::npos) << "the work must stay unsaved: " << r.out;
  EXPECT_NE(r.out.find("title=table.ctab*"), std::string::npos) << r.out;
  EXPECT_EQ(bytesOf(table), before) << "the old file was changed";
  EXPECT_EQ(filesIn(dir.file("work")), std::vector<std::string>{"table.ctab"})
      << "the partial temporary file was left behind";
}

TEST(StudioSaves, AReadOnlyFolderFailsTheSaveSaysSoAndKeepsTheOldFileAndTheWork) {
  ScratchDir dir;
  const std::string folder = dir.file("readonly"), table = dir.file("readonly/table.ctab");
  fs::create_directories(folder);
  fs::copy_file(std::string(CTAB_SOURCE_DIR) + "/resources/default.ctab", table);
  const Bytes before = bytesOf(table);
  // The helper saves as the user nobody when run as root: the folders on the way must
  // let it through to the table.
  ::chmod(dir.path().c_str(), 0755);
  ::chmod(folder.c_str(), 0555);
  auto r = runProgram(CTAB_SAVE_HELPER, dir, {"save", table, kFrame, "--drop-root"},
                      environmentFor(dir));
  ::chmod(folder.c_str(), 0755);  // for the scratch folder's removal
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
  const std::string errors = errorLines(r.out);
  EXPECT_NE(errors.find(table + ": cannot save: cannot create a file in " + folder),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("modified=1"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("title=table.ctab*"), std::string::npos) << r.out;
  EXPECT_EQ(bytesOf(table), before);
  EXPECT_EQ(filesIn(folder), std::vector<std::string>{"table.ctab"});
}

// A table whose file is large (random cells compress badly), so that a kill often
// lands inside its write.
TableDocument noisyTable() {
  auto doc = loadTable(std::string(CTAB_SOURCE_DIR) + "/resources/default.ctab").value();
  std::mt19937 rng(24);
  const int classes = doc.classes.size();
  for (std::uint32_t i = 0; i < std::uint32_t(kTableCells); ++i)
    doc.table.setCell(i, ClassBits(rng() & ((1u << classes) - 1)));
  return doc;
}

TEST(StudioSaves, ASaveKilledAtARandomMomentLeavesTheOldFileOrTheNewOneWhole) {
  ScratchDir dir;
  const std::string a = dir.file("a.ctab"), b = dir.file("b.ctab");
  fs::create_directories(dir.file("work"));
  const std::string target = dir.file("work/table.ctab");
  fs::copy_file(std::string(CTAB_SOURCE_DIR) + "/resources/default.ctab", a);
  ASSERT_TRUE(saveTable(b, noisyTable()).ok());
  fs::copy_file(a, target);
  const auto tableA = loadTable(a).value().table, tableB = loadTable(b).value().table;
  std::mt19937 rng(7);
  int foundA = 0, foundB = 0, killedMidWrite = 0;
  const int kills = 60;
  for (int i = 0; i < kills; ++i) {
    Child saver({CTAB_SAVE_HELPER, "loop", a, b, target}, {"QT_QPA_PLATFORM=offscreen"});
    ASSERT_TRUE(saver.started());
    ASSERT_TRUE(saver.waitFor("saving", 60000));
    std::this_thread::sleep_for(std::chrono::microseconds(rng() % 60000));
    saver.kill();
    auto loaded = loadTable(target);
    ASSERT_TRUE(loaded.ok()) << "kill " << i << " left a broken file: " << loaded.error().message;
    if (loaded->table == tableA)
      ++foundA;
    else if (loaded->table == tableB)
      ++foundB;
    else
      FAIL() << "kill " << i << " left a table that is neither the old one nor the new one";
    // A temporary file beside it is the write the kill cut short; it is not the table.
    for (const std::string& name : filesIn(dir.file("work")))
      if (name != "table.ctab") {
        ++killedMidWrite;
        fs::remove(dir.file("work/" + name));
      }
  }
  std::printf("[ saves  ] %d kills: the old table %d times, the new one %d, %d inside a write\n",
              kills, foundA, foundB, killedMidWrite);
  EXPECT_EQ(foundA + foundB, kills);
}

}  // namespace
}  // namespace ctab::test
