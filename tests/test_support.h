// Helpers shared by the tests: scratch directories, the shared robot data, random tables.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <gtest/gtest.h>
#include <random>
#include <string>

#include "ctab/color_table.h"
#include "ctab/file_io.h"

namespace ctab::test {

namespace fs = std::filesystem;

/// A fresh directory per test, removed afterwards.
class ScratchDir {
 public:
  ScratchDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string("ctab-") + (info ? info->test_suite_name() : "t") + "-" +
                       (info ? info->name() : "x") + "-" + std::to_string(std::random_device{}());
    for (char& c : name)
      if (c == '/') c = '_';
    path_ = fs::temp_directory_path() / name;
    fs::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

/// ../shared beside the project: real robot data that the repository does not copy.
inline fs::path sharedDir() {
  return fs::path(CTAB_SHARED_DIR);
}

#define CTAB_REQUIRE_SHARED(relative)                                                  \
  do {                                                                                 \
    if (!std::filesystem::exists(::ctab::test::sharedDir() / (relative)))              \
      GTEST_SKIP() << "needs " << (::ctab::test::sharedDir() / (relative)).string()    \
                   << " (the shared robot data beside the project); not present here"; \
  } while (0)

/// A table of random blobs of classes: many cells none, runs of equal values (so
/// run-length formats are exercised), and ambiguous sets when allowed.
inline ColorTable randomTable(std::mt19937& rng, int classes, bool ambiguous,
                              double density = 0.2) {
  std::vector<ClassBits> cells(kTableCells, 0);
  std::uniform_real_distribution<double> unit(0, 1);
  std::uniform_int_distribution<int> cls(0, classes - 1);
  std::uniform_int_distribution<int> runLength(1, 300);
  for (std::size_t i = 0; i < cells.size();) {
    const std::size_t n = static_cast<std::size_t>(runLength(rng));
    ClassBits v = 0;
    if (unit(rng) < density) {
      v = static_cast<ClassBits>(1u << cls(rng));
      if (ambiguous && unit(rng) < 0.3) v = static_cast<ClassBits>(v | (1u << cls(rng)));
    }
    for (std::size_t k = 0; k < n && i < cells.size(); ++k)
      cells[i++] = v;
  }
  return ColorTable(std::move(cells));
}

// Flips, overwrites, inserts and cuts bytes.
inline Bytes mutate(const Bytes& good, std::mt19937& rng) {
  Bytes b = good;
  const int edits = 1 + static_cast<int>(rng() % 4);
  for (int e = 0; e < edits && !b.empty(); ++e) {
    const std::size_t at = rng() % b.size();
    switch (rng() % 4) {
      case 0:
        b[at] ^= static_cast<std::uint8_t>(1u << (rng() % 8));
        break;
      case 1:
        b[at] = static_cast<std::uint8_t>(rng());
        break;
      case 2:
        b.insert(b.begin() + static_cast<long>(at), static_cast<std::uint8_t>(rng()));
        break;
      default:
        b.resize(at);
        break;
    }
  }
  return b;
}

inline void writeBytes(const std::string& path, const Bytes& bytes) {
  ASSERT_TRUE(writeFileAtomically(path, bytes).ok()) << path;
}

}  // namespace ctab::test
