// Writes the benchmark's synthetic scenes as raw YCbCr 4:4:4 frames with their tables,
// so that `ctab bench` and `ctab segment` can be run on exactly what the benchmarks
// measure (PNG would move colours across cell borders through RGB rounding):
//   ctab_write_bench_scenes DIR          (DIR is created if missing)
//   ctab bench --table DIR/speckle.ctab --raw yuv444 --size 640x480 DIR/speckle*.yuv
#include <cstdio>
#include <filesystem>
#include <string>
#include <system_error>

#include "ctab/file_io.h"
#include "ctab/table_io.h"

#include "synthetic_scene.h"

namespace {

// The frame as DIR/NAME.yuv and, unless it shares another's, its table as DIR/NAME.ctab.
int write(const std::string& dir, const std::string& name, const ctab::bench::SyntheticScene& s,
          bool withTable = true) {
  const ctab::Status frame =
      ctab::writeFileAtomically(dir + "/" + name + ".yuv", ctab::Bytes(s.image.pixels));
  if (!frame) {
    std::fprintf(stderr, "%s\n", frame.error().message.c_str());
    return 1;
  }
  std::printf("%s/%s.yuv (%dx%d yuv444)", dir.c_str(), name.c_str(), s.image.width, s.image.height);
  if (!withTable) {
    std::printf("\n");
    return 0;
  }
  const auto table = ctab::saveTable(dir + "/" + name + ".ctab", {s.classes, s.table, {}});
  if (!table) {
    std::fprintf(stderr, "\n%s\n", table.error().message.c_str());
    return 1;
  }
  std::printf(" with %s/%s.ctab\n", dir.c_str(), name.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s DIR\n", argv[0]);
    return 2;
  }
  const std::string dir = argv[1];
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) {
    std::fprintf(stderr, "%s: cannot create the directory: %s\n", dir.c_str(),
                 error.message().c_str());
    return 1;
  }
  if (write(dir, "field", ctab::bench::makeFieldScene(1, false)) ||
      write(dir, "field_half_ambiguous", ctab::bench::makeFieldScene(1, true)) ||
      write(dir, "speckle", ctab::bench::makeSpeckleScene()))
    return 1;
  // Seven more speckle frames with the same table, as the benchmark takes them in
  // turn: `ctab bench ... DIR/speckle*.yuv` (one repeated frame trains the branch
  // predictor on its outcomes).
  for (std::uint32_t seed = 2; seed <= 8; ++seed)
    if (write(dir, "speckle_" + std::to_string(seed), ctab::bench::makeSpeckleScene(seed), false))
      return 1;
  return 0;
}
