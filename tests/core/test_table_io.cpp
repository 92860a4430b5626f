#include <filesystem>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include "ctab/color_detection_table.h"
#include "ctab/file_io.h"
#include "ctab/formats/ctab_format.h"
#include "ctab/table_io.h"

#include "test_support.h"

namespace ctab {
namespace {

using test::ScratchDir;

TableDocument sample(std::uint32_t seed, bool ambiguous = true) {
  std::mt19937 rng(seed);
  TableDocument doc;
  doc.table = test::randomTable(rng, 7, ambiguous);
  doc.metadata = {{"venue", "lab"}};
  return doc;
}

TEST(TableIo, FormatComesFromTheExtension) {
  EXPECT_EQ(formatFromPath("a/b.CTAB"), TableFormat::Ctab);
  EXPECT_EQ(formatFromPath("x.c64"), TableFormat::C64);
  EXPECT_EQ(formatFromPath("x.raw"), TableFormat::Raw);
  EXPECT_EQ(formatFromPath("x.cdt"), TableFormat::Cdt);
  EXPECT_FALSE(formatFromPath("x.png"));
  EXPECT_FALSE(formatFromPath("dir.ctab/file"));
}

TEST(TableIo, CtabToC64ToCtabKeepsEveryCell) {
  ScratchDir dir;
  TableDocument doc = sample(1);
  doc.classes = ClassSet::bhuman();  // .c64 maps classes by name into B-Human's enum
  ASSERT_TRUE(saveTable(dir.file("a.ctab"), doc).ok());
  auto a = loadTable(dir.file("a.ctab"));
  ASSERT_TRUE(a.ok());
  auto warnings = saveTable(dir.file("b.c64"), a.value());
  ASSERT_TRUE(warnings.ok()) << warnings.error().message;
  EXPECT_FALSE(warnings->empty());  // metadata is not kept by .c64
  LoadOptions names;
  names.classes = doc.classes;
  auto b = loadTable(dir.file("b.c64"), names);
  ASSERT_TRUE(b.ok()) << b.error().message;
  ASSERT_TRUE(saveTable(dir.file("c.ctab"), b.value()).ok());
  auto c = loadTable(dir.file("c.ctab"));
  ASSERT_TRUE(c.ok());
  EXPECT_EQ(c->table, doc.table);
  EXPECT_EQ(c->classes, doc.classes);
}

// Issue 29: the clicks' frames are stored relative to the .ctab, so that a folder of
// table and frames moved to another laptop goes on calibrating; in memory they are
// absolute, whichever way the table is saved (one table or a set).
TEST(TableIo, ClickFramesAreStoredRelativeToTheTableAndFollowAMovedFolder) {
  ScratchDir dir;
  const std::string before = dir.file("laptop-a/venue"), after = dir.file("laptop-b/copy");
  std::filesystem::create_directories(before + "/frames");
  TableDocument doc;
  CalibrationClick near, far;
  near.frame = before + "/frames/f.png";
  near.colours = {{10, 20, 30}};
  far.frame = "/elsewhere/g.png";
  far.colours = {{40, 50, 60}};
  doc.clicks = {near, far};
  for (bool asSet : {false, true}) {
    const std::string table = before + "/t.ctab";
    ASSERT_TRUE((asSet ? saveTableSet(table, setOf(doc, "top")) : saveTable(table, doc)).ok());
    auto bytes = readFileBytes(table);
    auto raw = decodeCtabSet(bytes.value(), table);
    ASSERT_TRUE(raw.ok());
    EXPECT_EQ(raw->tables[0].clicks[0].frame, "frames/f.png");
    EXPECT_EQ(raw->tables[0].clicks[1].frame,
              std::filesystem::path("/elsewhere/g.png").lexically_relative(before).generic_string());
    auto loaded = loadTable(table);
    ASSERT_TRUE(loaded.ok());
    EXPECT_EQ(loaded->clicks, doc.clicks);
    std::filesystem::remove_all(dir.file("laptop-b"));
    std::filesystem::create_directories(dir.file("laptop-b"));
    std::filesystem::copy(before, after, std::filesystem::copy_options::recursive);
    auto moved = loadTableSet(after + "/t.ctab");
    ASSERT_TRUE(moved.ok());
    EXPECT_EQ(moved->tables[0].clicks[0].frame, after + "/frames/f.png");
  }
}

TEST(TableIo, RawRoundTripKeepsEveryCell) {
  ScratchDir dir;
  const TableDocument doc = sample(2);
  ASSERT_TRUE(saveTable(dir.file("t.raw"), doc).ok());
  auto back = loadTable(dir.file("t.raw"));
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back->table, doc.table);
}

TEST(TableIo, CdtRoundTripKeepsEveryCellOfARectangleTable) {
  ScratchDir dir;
  ColorDetectionTable cdt;
  cdt.setRect(0, 12, CdtRect{60, 110, 160, 220});
  cdt.setRect(3, 12, CdtRect{100, 140, 200, 250});  // overlaps orange: ambiguous cells
  cdt.setRect(5, 9, CdtRect{80, 120, 80, 120});
  TableDocument doc{cdt.classes(), cdt.rasterize(), {{"author", "x"}}};
  auto warnings = saveTable(dir.file("t.cdt"), doc);
  ASSERT_TRUE(warnings.ok());
  EXPECT_TRUE(warnings->empty());
  auto back = loadTable(dir.file("t.cdt"));
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back->table, doc.table);
  EXPECT_GT(computeStats(back->table).ambiguous, 0u);
  EXPECT_EQ(back->metadata, doc.metadata);
}

TEST(TableIo, CdtOfATableThatIsNotRectanglesWarns) {
  ScratchDir dir;
  auto warnings = saveTable(dir.file("t.cdt"), sample(3));
  ASSERT_TRUE(warnings.ok());
  ASSERT_EQ(warnings->size(), 1u);
  EXPECT_NE(warnings->front().find("cells differ"), std::string::npos);
}

TEST(TableIo, ClassesOptionRenamesAndIsChecked) {
  ScratchDir dir;
  ASSERT_TRUE(saveTable(dir.file("t.ctab"), sample(4)).ok());
  LoadOptions renamed;
  renamed.classes = ClassSet::fromList("a,b,c,d,e,f,g").value();
  auto doc = loadTable(dir.file("t.ctab"), renamed);
  ASSERT_TRUE(doc.ok()) << doc.error().message;
  EXPECT_EQ(doc->classes.at(6).name, "g");
  LoadOptions tooFew;
  tooFew.classes = ClassSet::fromList("a,b").value();
  auto bad = loadTable(dir.file("t.ctab"), tooFew);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("t.ctab: cells use class bits"), std::string::npos);
}

TEST(TableIo, MissingDirectoryAndUnknownFilesAreClearErrors) {
  ScratchDir dir;
  EXPECT_EQ(loadTable(dir.file("none.ctab")).error().message,
            dir.file("none.ctab") + ": no such file");
  ASSERT_EQ(::mkdir(dir.file("d.ctab").c_str(), 0755), 0);
  EXPECT_EQ(loadTable(dir.file("d.ctab")).error().message,
            dir.file("d.ctab") + ": is a directory, not a file");
  EXPECT_NE(loadTable(dir.file("x.png")).error().message.find("unknown table format"),
            std::string::npos);
  test::writeBytes(dir.file("empty.ctab"), {});
  EXPECT_EQ(loadTable(dir.file("empty.ctab")).error().message,
            dir.file("empty.ctab") + ": file is empty");
}

TEST(TableIo, FilesThatFailToReadAreClearErrors) {
  // /proc/self/mem exists and is a regular file, but reading offset 0 fails for anyone.
  auto mem = readFileBytes("/proc/self/mem");
  ASSERT_FALSE(mem.ok());
  EXPECT_NE(mem.error().message.find("/proc/self/mem: cannot read"), std::string::npos)
      << mem.error().message;
}

TEST(TableIo, FilesWithoutReadPermissionAreClearErrors) {
  if (::geteuid() == 0) GTEST_SKIP() << "running as root: file permissions do not apply";
  ScratchDir dir;
  ASSERT_TRUE(saveTable(dir.file("t.ctab"), sample(5)).ok());
  ::chmod(dir.file("t.ctab").c_str(), 0);
  EXPECT_NE(loadTable(dir.file("t.ctab")).error().message.find("cannot open"), std::string::npos);
}

TEST(TableIo, AFailedSaveLeavesTheOldFileAndNoTemporary) {
  ScratchDir dir;
  const std::string path = dir.file("t.ctab");
  const TableDocument old = sample(6);
  ASSERT_TRUE(saveTable(path, old).ok());
  // Block the temporary file's name with a directory, so the save cannot write.
  const std::string blocker = path + ".tmp-" + std::to_string(::getpid());
  ASSERT_EQ(::mkdir(blocker.c_str(), 0755), 0);
  auto failed = saveTable(path, sample(7));
  ASSERT_FALSE(failed.ok());
  EXPECT_NE(failed.error().message.find(path + ": cannot save"), std::string::npos);
  ::rmdir(blocker.c_str());
  EXPECT_EQ(loadTable(path)->table, old.table);
  // A .c64 that cannot be encoded is never started: nothing appears on disk (skyblue
  // has no B-Human class).
  TableDocument skyblue;
  (void)skyblue.table.setCell(0, static_cast<ClassBits>(1u << *skyblue.classes.indexOf("skyblue")));
  EXPECT_FALSE(saveTable(dir.file("x.c64"), skyblue).ok());
  EXPECT_FALSE(std::filesystem::exists(dir.file("x.c64")));
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir.path()))
    ++entries;
  EXPECT_EQ(entries, 1u);  // only t.ctab
}

// Issue 19: a save into /proc said "No such file or directory" of a folder that exists.
TEST(TableIo, ASaveThatCannotCreateItsFileSaysWhyAboutTheFolder) {
  auto proc = saveTable("/proc/table.ctab", sample(8));
  ASSERT_FALSE(proc.ok());
  EXPECT_NE(proc.error().message.find("/proc/table.ctab: cannot save: cannot create a file in /proc"),
            std::string::npos)
      << proc.error().message;
  ScratchDir dir;
  const std::string missing = dir.file("no-such-folder") + "/t.ctab";
  auto absent = saveTable(missing, sample(8));
  ASSERT_FALSE(absent.ok());
  EXPECT_NE(absent.error().message.find("the folder " + dir.file("no-such-folder") + " does not exist"),
            std::string::npos)
      << absent.error().message;
}

}  // namespace
}  // namespace ctab
