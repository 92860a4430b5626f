#include "fuzz_targets.h"

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <map>
#include <string>

#include "ctab/click_samples.h"
#include "ctab/evaluation.h"
#include "ctab/formats/foreign_formats.h"
#include "ctab/image_io.h"
#include "ctab/motion_file.h"
#include "ctab/table_io.h"

namespace ctab::fuzz {
namespace {

FindingHandler handler = nullptr;

[[noreturn]] void finding(const std::string& what) {
  if (handler) handler(what);  // a test's: it throws
  std::fprintf(stderr, "ctab fuzz finding: %s\n", what.c_str());
  std::abort();
}

void checkError(const Error& e, const std::string& path) {
  if (e.message.empty()) finding("an empty error message");
  if (e.message.find('\n') != std::string::npos) finding("an error of several lines: " + e.message);
  if (e.message.find(path) == std::string::npos && e.message.find("sample") == std::string::npos)
    finding("an error that does not name the file: " + e.message);
}

template <typename T, typename Check>
void expect(const Result<T>& result, const std::string& path, Check check) {
  if (!result) return checkError(result.error(), path);
  check(result.value());
}

void checkTable(const TableDocument& doc) {
  if (doc.classes.size() > kMaxClasses) finding("a table with more than 8 classes");
}

void checkImage(const LoadedImage& image) {
  const std::uint64_t pixels = std::uint64_t(image.view.width) * std::uint64_t(image.view.height);
  if (pixels == 0 || pixels > kMaxImagePixels) finding("an image of impossible size");
  // Decoded images are YCbCr 4:4:4; raw frames keep their camera layout.
  const std::uint64_t expected =
      std::uint64_t(rowBytes(image.view.format, image.view.width)) * std::uint64_t(image.view.height);
  if (image.bytes.size() != expected)
    finding("an image whose bytes are not its pixels");
}

struct Target {
  std::string suffix;  ///< the scratch file's ending, as the reader tells formats apart
  std::function<void(const std::string& path, const std::string& text)> read;
};

Target tableTarget(const std::string& suffix, const std::string& format = {}) {
  return {suffix, [format](const std::string& path, const std::string&) {
            LoadOptions options;
            options.format = format;
            expect(loadTable(path, options), path, checkTable);
          }};
}

const std::map<std::string, Target>& targets() {
  static const ClassSet classes = ClassSet::defaults();
  static const std::map<std::string, Target> all{
      {"ctab",
       {".ctab",
        [](const std::string& path, const std::string&) {
          expect(loadTableSet(path), path, [](const TableSet& set) {
            if (set.tables.empty()) finding("a set without tables");
          });
        }}},
      {"c64", tableTarget(".c64")},
      {"raw", tableTarget(".raw")},
      {"cdt",
       {".cdt",
        [](const std::string& path, const std::string&) {
          expect(loadCdt(path), path, [](const CdtDocument&) {});
        }}},
      {"ssl_vision", tableTarget(".xml", "ssl-vision")},
      {"nubots_lut", tableTarget(".lut", "nubots-lut")},
      {"nubots_yaml", tableTarget(".yaml", "nubots-yaml")},
      {"runswift_nnmc", tableTarget(".nnmc", "runswift")},
      {"runswift_bz2", tableTarget(".nnmc.bz2", "runswift")},
      {"ut_col", tableTarget(".col", "villa")},
      {"nbites_mtb", tableTarget(".mtb", "nbites")},
      {"upenn_raw", tableTarget(".raw", "upenn")},
      {"naoth_c64", tableTarget(".c64", "naoth")},
      {"png", {".png", [](const std::string& p, const std::string&) { expect(loadImageFile(p), p, checkImage); }}},
      {"jpeg", {".jpg", [](const std::string& p, const std::string&) { expect(loadImageFile(p), p, checkImage); }}},
      {"bmp", {".bmp", [](const std::string& p, const std::string&) { expect(loadImageFile(p), p, checkImage); }}},
      {"pgm_truth",
       {".pgm",
        [](const std::string& p, const std::string&) {
          expect(loadLabelImage(p), p, [](const ClassImage& image) {
            if (image.pixels.size() != std::size_t(image.width) * std::size_t(image.height))
              finding("a truth image whose bytes are not its pixels");
          });
        }}},
      {"raw_frame",
       {".yuyv",
        [](const std::string& p, const std::string& text) {
          // The first byte picks the layout and size a user would give with --raw --size.
          const PixelFormat formats[] = {PixelFormat::Ycbcr444, PixelFormat::Yuyv422,
                                         PixelFormat::YuyvMacroPixel};
          const int sizes[][2] = {{320, 240}, {2, 1}, {4, 2}, {1, 1}};
          const unsigned pick = text.empty() ? 0 : static_cast<unsigned char>(text[0]);
          const int* size = sizes[(pick >> 2) % 4];
          expect(loadRawImage(p, formats[pick % 3], size[0], size[1]), p, checkImage);
        }}},
      {"truth_map",
       {".map",
        [](const std::string& p, const std::string& text) {
          expect(TruthMapping::parse(text, p, classes), p, [](const TruthMapping&) {});
        }}},
      {"class_map",
       {".map",
        [](const std::string& p, const std::string&) {
          expect(loadClassMap(p), p, [](const ForeignClassMap&) {});
        }}},
      {"motion_json",
       {".json",
        [](const std::string& p, const std::string&) {
          expect(loadMotionFile(p), p, [](const MotionFile&) {});
        }}},
      {"samples_json",
       {".json",
        [](const std::string& p, const std::string& text) {
          expect(parseClickSamples(text, p), p, [](const std::vector<ClickSample>&) {});
        }}},
  };
  return all;
}

}  // namespace

void setFindingHandler(FindingHandler h) {
  handler = h;
}

std::vector<std::string> readerNames() {
  std::vector<std::string> names;
  for (const auto& entry : targets()) names.push_back(entry.first);
  return names;
}

bool runReader(const std::string& name, const std::uint8_t* data, std::size_t size) {
  const auto it = targets().find(name);
  if (it == targets().end()) return false;
  const Target& target = it->second;
  // One scratch file per process and reader (libFuzzer's -fork and -jobs run several).
  const char* dir = std::getenv("TMPDIR");
  const std::string path = std::string(dir && *dir ? dir : "/tmp") + "/ctab_fuzz_" +
                           std::to_string(::getpid()) + "_" + name + target.suffix;
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  target.read(path, std::string(reinterpret_cast<const char*>(data), size));
  std::remove(path.c_str());
  return true;
}

}  // namespace ctab::fuzz
