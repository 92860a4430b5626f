// Crash recovery as a user meets it: the editor paints, autosaves, is killed with
// SIGKILL; started again it offers the work back, and recovering gives the table as
// of the last autosave, cell for cell. A damaged recovery file is reported and kept.
#include <filesystem>
#include <gtest/gtest.h>

#include "ctab/table_io.h"

#include "cli/cli_runner.h"
#include "ui/child_process.h"

namespace ctab::test {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> recoveryFiles(const fs::path& dataHome) {
  std::vector<fs::path> files;
  const fs::path dir = dataHome / "ColortableStudio" / "ctab-studio" / "recovery";
  if (fs::is_directory(dir))
    for (const auto& e : fs::directory_iterator(dir))
      files.push_back(e.path());
  return files;
}

TEST(StudioRecovery, AKilledEditorOffersItsAutosavedWorkBackCellForCell) {
  ScratchDir dir;
  const std::string table = dir.file("table.ctab"), expected = dir.file("expected.ctab"),
                    recovered = dir.file("recovered.ctab");
  fs::copy_file(std::string(CTAB_SOURCE_DIR) + "/resources/default.ctab", table);
  const std::vector<std::string> env = {"XDG_DATA_HOME=" + dir.file("data"),
                                        "XDG_CONFIG_HOME=" + dir.file("config"),
                                        "QT_QPA_PLATFORM=offscreen"};
  std::string envPrefix;
  for (const auto& e : env)
    envPrefix += e + " ";
  {
    Child editor({CTAB_RECOVERY_HELPER, "paint", table,
                  std::string(CTAB_SOURCE_DIR) + "/sample_images/scene_001.png", expected},
                 env);
    ASSERT_TRUE(editor.started());
    ASSERT_TRUE(editor.waitFor("autosaved", 60000));
    editor.kill();  // SIGKILL: no chance to clean up
  }
  ASSERT_EQ(recoveryFiles(dir.file("data")).size(), 1u);
  auto r = runProgram(CTAB_RECOVERY_HELPER, dir, {"recover", recovered}, envPrefix);
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("recovered modified=1"), std::string::npos) << r.out;
  auto want = loadTable(expected), got = loadTable(recovered), original = loadTable(table);
  ASSERT_TRUE(want.ok() && got.ok() && original.ok());
  EXPECT_TRUE(got->table == want->table)
      << "the recovered cells are not those of the last autosave";
  EXPECT_FALSE(got->table == original->table) << "the strokes were lost";
  EXPECT_EQ(got->metadata.count("recovery_of"), 0u);

  // Damage the recovery file the recovered session left: reported, kept, not loaded.
  const auto files = recoveryFiles(dir.file("data"));
  ASSERT_EQ(files.size(), 1u);
  fs::resize_file(files[0], fs::file_size(files[0]) / 2);
  auto damaged = runProgram(CTAB_RECOVERY_HELPER, dir, {"damaged"}, envPrefix);
  EXPECT_EQ(damaged.exitCode, 0) << damaged.err;
  EXPECT_NE(damaged.out.find("damaged-reported"), std::string::npos) << damaged.out;
  EXPECT_EQ(damaged.out.find("offered"), std::string::npos) << damaged.out;
  EXPECT_NE(damaged.out.find("modified=0"), std::string::npos) << damaged.out;
  EXPECT_TRUE(fs::exists(files[0]));
}

}  // namespace
}  // namespace ctab::test
