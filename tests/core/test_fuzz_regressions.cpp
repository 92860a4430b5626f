// Every input the fuzzers found a fault with (tests/fuzz/regressions/READER/*), read
// again by the same reader with the same checks, on every build: a fixed finding
// stays fixed without clang or libFuzzer (issue 24).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "ctab/table_io.h"
#include "fuzz/fuzz_targets.h"

namespace {

namespace fs = std::filesystem;

struct Finding : std::runtime_error {
  using std::runtime_error::runtime_error;
};

TEST(FuzzRegressions, EveryKeptInputIsReadAsAValueOrOneLine) {
  ctab::fuzz::setFindingHandler([](const std::string& what) { throw Finding(what); });
  const fs::path root = fs::path(CTAB_SOURCE_DIR) / "tests/fuzz/regressions";
  const std::vector<std::string> readers = ctab::fuzz::readerNames();
  int inputs = 0;
  for (const auto& folder : fs::directory_iterator(root)) {
    const std::string reader = folder.path().filename().string();
    ASSERT_NE(std::find(readers.begin(), readers.end(), reader), readers.end())
        << folder.path() << " names no reader";
    for (const auto& file : fs::directory_iterator(folder.path())) {
      std::ifstream in(file.path(), std::ios::binary);
      const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      try {
        EXPECT_TRUE(ctab::fuzz::runReader(
            reader, reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()));
      } catch (const Finding& f) {
        ADD_FAILURE() << file.path() << ": " << f.what();
      }
      ++inputs;
    }
  }
  EXPECT_GT(inputs, 0);
  ctab::fuzz::setFindingHandler(nullptr);
}

TEST(FuzzRegressions, AControlCharacterInALibrarysMessageIsEscaped) {
  // The first finding: yaml-cpp quotes the escape it choked on, here a newline, and the
  // error was two lines. Now the byte is written as \x0a.
  const fs::path input = fs::path(CTAB_SOURCE_DIR) /
                         "tests/fuzz/regressions/nubots_yaml/escape_newline_in_message";
  const fs::path copy = fs::temp_directory_path() / "ctab_regression_escape.yaml";
  fs::copy_file(input, copy, fs::copy_options::overwrite_existing);
  ctab::LoadOptions options;
  options.format = "nubots-yaml";
  const auto loaded = ctab::loadTable(copy.string(), options);
  fs::remove(copy);
  ASSERT_FALSE(loaded);
  EXPECT_EQ(loaded.error().message.find('\n'), std::string::npos) << loaded.error().message;
  EXPECT_NE(loaded.error().message.find("\\x0a"), std::string::npos) << loaded.error().message;
  EXPECT_FALSE(ctab::fuzz::runReader("no-such-reader", nullptr, 0));
}

}  // namespace
