// Seeds for the fuzz targets that the repository holds no file of: the starting table
// written in every format we write, raw frames of each layout, and one good file of
// each text format the tools read. bash build.sh fuzz runs it before fuzzing;
// the repository's own files and ../shared/data are added from tests/fuzz/seeds.txt.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "ctab/table_io.h"

namespace {

namespace fs = std::filesystem;

void text(const fs::path& dir, const std::string& name, const std::string& content) {
  fs::create_directories(dir);
  std::ofstream(dir / name, std::ios::binary) << content;
}

bool table(const ctab::TableDocument& doc, const fs::path& dir, const std::string& name,
           const std::string& format) {
  fs::create_directories(dir);
  ctab::SaveOptions options;
  options.format = format;
  auto saved = ctab::saveTable((dir / name).string(), doc, options);
  if (!saved) {
    // Formats without sky-blue and blue goals (B-Human's .c64, NUbots' YAML) leave
    // them out, as a user's --drop would.
    options.exportOptions.mapping.drop = {"skyblue", "blue"};
    saved = ctab::saveTable((dir / name).string(), doc, options);
  }
  if (!saved) std::fprintf(stderr, "write_seeds: %s\n", saved.error().message.c_str());
  return saved.ok();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: write_seeds OUT_DIR REPOSITORY\n");
    return 2;
  }
  const fs::path out = argv[1], repo = argv[2];
  auto loaded = ctab::loadTable((repo / "resources/default.ctab").string());
  if (!loaded) {
    std::fprintf(stderr, "write_seeds: %s\n", loaded.error().message.c_str());
    return 2;
  }
  const ctab::TableDocument& doc = loaded.value();
  bool ok = true;
  ok &= table(doc, out / "c64", "default.c64", "");
  ok &= table(doc, out / "raw", "default.raw", "");
  ok &= table(doc, out / "ctab", "default.ctab", "");
  const struct {
    const char* target;
    const char* name;
    const char* format;
  } foreign[] = {{"ssl_vision", "default.xml", "ssl-vision"}, {"nubots_lut", "default.lut", "nubots-lut"},
                 {"nubots_yaml", "default.yaml", "nubots-yaml"}, {"runswift_nnmc", "default.nnmc", "runswift"},
                 {"runswift_bz2", "default.nnmc.bz2", "runswift"}, {"ut_col", "default.col", "villa"},
                 {"nbites_mtb", "default.mtb", "nbites"}, {"upenn_raw", "default.raw", "upenn"},
                 {"naoth_c64", "default.c64", "naoth"}};
  for (const auto& f : foreign) ok &= table(doc, out / f.target, f.name, f.format);
  // Raw frames: the first byte picks the layout and size (see fuzz_readers.cpp).
  text(out / "raw_frame", "444_2x1.yuyv", std::string(1, char(4)) + std::string(5, char(128)));
  text(out / "raw_frame", "422_2x1.yuyv", std::string(1, char(5)) + std::string(3, char(90)));
  // A 2x1 24-bit BMP (rows padded to 4 bytes).
  std::string bmp = "BM";
  auto le32 = [&](std::uint32_t v) {
    for (int shift = 0; shift < 32; shift += 8) bmp += char(v >> shift);
  };
  le32(62), le32(0), le32(54), le32(40), le32(2), le32(1);
  bmp += std::string("\x01\x00\x18\x00", 4);
  le32(0), le32(8), le32(2835), le32(2835), le32(0), le32(0);
  bmp += std::string("\x00\x80\xff\xff\x80\x00\x00\x00", 8);
  text(out / "bmp", "tiny.bmp", bmp);
  text(out / "motion_json", "motion.json",
       R"({"camera": {"f": 289, "cx": 160, "cy": 120, "width": 320, "height": 240},
 "rate": 30, "ref_fraction": 0.75, "model": "exact",
 "frames": {"frame_001.png": {"r_prev": [1, 0, 0, 0, 1, 0, 0, 0, 1],
                              "r_cur": [1, 0, 0, 0, 1, 0, 0, 0, 1], "dt": 0.0333}}})");
  text(out / "samples_json", "samples.json",
       R"([{"image": "scene_001.png", "x": 66, "y": 139, "class": "orange", "radius": 3},
 {"image": "scene_001.png", "x": 100, "y": 200, "class": "green"}])");
  text(out / "class_map", "classes.map", "# theirs = ours\norange = orange\nfield = green\nline = white\n");
  return ok ? 0 : 1;
}
