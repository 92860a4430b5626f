// Saves and the stamps that tell another program's write (issue 24): a save replaces
// the file whole and leaves nothing beside it; a failed one leaves the old file; a
// stamp changes with any byte and with the size, and not with a rewrite of the same
// bytes.
#include <filesystem>
#include <gtest/gtest.h>
#include <unistd.h>
#include <sys/wait.h>
#include <random>

#include "ctab/file_io.h"
#include "ctab/table_io.h"

#include "test_support.h"

namespace ctab::test {
namespace {

namespace fs = std::filesystem;

Bytes randomBytes(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  Bytes b(n);
  for (auto& v : b)
    v = std::uint8_t(rng());
  return b;
}

TEST(FileStamps, ChangeWithEveryByteAndTheSizeButNotWithTheSameBytesAgain) {
  ScratchDir dir;
  const std::string path = dir.file("table.ctab");
  EXPECT_FALSE(stampFile(path).exists) << "a missing file has no stamp";
  const Bytes original = randomBytes(5000, 1);
  ASSERT_TRUE(writeFileAtomically(path, original).ok());
  const FileStamp first = stampFile(path);
  EXPECT_TRUE(first.exists);
  EXPECT_EQ(first.size, original.size());
  ASSERT_TRUE(writeFileAtomically(path, original).ok());
  EXPECT_EQ(stampFile(path), first) << "the same bytes written again are the same file";
  // Every single flipped byte, at 200 random places, and one byte more or less.
  std::mt19937 rng(2);
  for (int i = 0; i < 200; ++i) {
    Bytes changed = original;
    changed[rng() % changed.size()] ^= std::uint8_t(1u << (rng() % 8));
    ASSERT_TRUE(writeFileAtomically(path, changed).ok());
    EXPECT_NE(stampFile(path), first) << "flip " << i;
  }
  for (const std::size_t n : {original.size() - 1, original.size() + 1}) {
    Bytes resized = original;
    resized.resize(n, 0);
    ASSERT_TRUE(writeFileAtomically(path, resized).ok());
    EXPECT_NE(stampFile(path), first);
  }
}

// A .ctab ends with the CRC-32 of what precedes it, so every .ctab has the same
// whole-file CRC-32: a stamp made of one told no two tables of one size apart (found
// by renaming a class to a name of the same length in another editor).
TEST(FileStamps, TellTwoTablesOfTheSameSizeApart) {
  ScratchDir dir;
  auto doc = loadTable(std::string(CTAB_SOURCE_DIR) + "/resources/default.ctab").value();
  const std::string mine = dir.file("mine.ctab"), theirs = dir.file("theirs.ctab");
  ASSERT_TRUE(saveTable(mine, doc).ok());
  const int white = doc.classes.indexOf("white").value();
  std::vector<std::string> names;
  for (const BaseClass& c : doc.classes.all())
    names.push_back(c.name == "white" ? "lines" : c.name);
  doc.classes = ClassSet::fromNames(names).value();
  ASSERT_EQ(doc.classes.at(white).name, "lines");
  ASSERT_TRUE(saveTable(theirs, doc).ok());
  ASSERT_EQ(fs::file_size(mine), fs::file_size(theirs)) << "the case needs two files of one size";
  ASSERT_NE(readFileBytes(mine).value(), readFileBytes(theirs).value());
  EXPECT_NE(stampFile(mine), stampFile(theirs));
}

TEST(FileStamps, ASaveLeavesOnlyTheFileAndAFailedOneTheOldFile) {
  ScratchDir dir;
  const std::string path = dir.file("table.ctab");
  const Bytes old = randomBytes(3000, 3);
  ASSERT_TRUE(writeFileAtomically(path, old).ok());
  ASSERT_TRUE(writeFileAtomically(path, randomBytes(4000, 4)).ok());
  EXPECT_EQ(readFileBytes(path).value(), randomBytes(4000, 4));
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir.path()))
    names.push_back(e.path().filename().string());
  EXPECT_EQ(names, std::vector<std::string>{"table.ctab"}) << "a temporary file was left";
  // A save onto a folder fails, naming it, and changes nothing.
  fs::create_directories(dir.file("folder.ctab"));
  auto failed = writeFileAtomically(dir.file("folder.ctab"), old);
  ASSERT_FALSE(failed.ok());
  EXPECT_NE(failed.error().message.find(dir.file("folder.ctab")), std::string::npos);
  EXPECT_TRUE(fs::is_directory(dir.file("folder.ctab")));
}

// Issue 29: a save killed mid-write leaves table.ctab.tmp-PID; the next open or save
// removes it when that process is gone, and leaves a running save's alone.
TEST(FileStamps, StaleTemporariesOfDeadSavesAreRemovedAndLiveOnesKept) {
  test::ScratchDir dir;
  const std::string table = dir.file("t.ctab");
  test::writeBytes(table, Bytes{1, 2, 3});
  // A process that has ended: a child that exits at once, reaped.
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ::waitpid(child, nullptr, 0);
  const std::string dead = table + ".tmp-" + std::to_string(child);
  const std::string running = table + ".tmp-" + std::to_string(::getpid());
  const std::string other = dir.file("u.ctab.tmp-") + std::to_string(child);
  const std::string notPid = table + ".tmp-abc";
  for (const std::string& f : {dead, running, other, notPid}) test::writeBytes(f, Bytes{9});
  const std::vector<std::string> removed = removeStaleTemporaries(table);
  EXPECT_EQ(removed, std::vector<std::string>{dead});
  EXPECT_FALSE(std::filesystem::exists(dead));
  for (const std::string& f : {running, other, notPid, table}) EXPECT_TRUE(std::filesystem::exists(f)) << f;
}

}  // namespace
}  // namespace ctab::test
