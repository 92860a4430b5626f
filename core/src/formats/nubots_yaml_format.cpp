// NUbots NUClear `LookUpTable.yaml` (spec section 4): the bit depths per channel and
// a string of one letter per cell, Y slowest. Written at 6/6/6, our own grid.
#include <yaml-cpp/yaml.h>

#include "ctab/formats/foreign_formats.h"

namespace ctab {
namespace {

Result<ForeignGrid> decodeYaml(const Bytes& bytes, const std::string& path, const ForeignSpec&) {
  if (bytes.empty()) return fileError(path, "file is empty");
  YAML::Node root;
  try {
    root = YAML::Load(std::string(bytes.begin(), bytes.end()));
  } catch (const YAML::Exception& e) {
    return fileError(path, "broken YAML at line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  if (!root.IsMap() || !root["bits"] || !root["lut"])
    return fileError(path, "expected the keys bits and lut of a NUbots LookUpTable");
  ForeignGrid grid;
  int* depths[] = {&grid.bitsY, &grid.bitsCb, &grid.bitsCr};
  const char* keys[] = {"y", "cb", "cr"};
  try {
    for (int i = 0; i < 3; ++i) {
      const YAML::Node n = root["bits"][keys[i]];
      if (!n) return fileError(path, std::string("bits has no ") + keys[i]);
      *depths[i] = n.as<int>();
      if (*depths[i] < 1 || *depths[i] > 8)
        return fileError(path, std::string("bits ") + keys[i] + " is " +
                                   std::to_string(*depths[i]) + ", not 1 to 8");
    }
  } catch (const YAML::Exception& e) {
    return fileError(
        path, "bit depths must be whole numbers (line " + std::to_string(e.mark.line + 1) + ")");
  }
  if (grid.bitsY + grid.bitsCb + grid.bitsCr > 21)
    return fileError(path, "bit depths add up to more than 21 (a table over 2 MB)");
  std::string lut;
  try {
    lut = root["lut"].as<std::string>();
  } catch (const YAML::Exception&) {
    return fileError(path, "lut is not a string of letters");
  }
  const std::size_t cells = std::size_t{1} << (grid.bitsY + grid.bitsCb + grid.bitsCr);
  // Their reader does not check the length; a table of the wrong length would read
  // past its end or leave cells unset, so here it is an error.
  if (lut.size() != cells)
    return fileError(path, "lut has " + std::to_string(lut.size()) + " letters; bits " +
                               std::to_string(grid.bitsY) + "/" + std::to_string(grid.bitsCb) +
                               "/" + std::to_string(grid.bitsCr) + " need " +
                               std::to_string(cells));
  grid.cells.assign(lut.begin(), lut.end());
  return grid;
}

Result<Bytes> encodeYaml(const ForeignGrid& grid, const std::string&, const ForeignSpec&) {
  // Exactly as their committed files: 34 bytes of header, no newline after the data.
  std::string text = "bits:\n  y: 6\n  cb: 6\n  cr: 6\nlut: ";
  text.append(grid.cells.begin(), grid.cells.end());
  return Bytes(text.begin(), text.end());
}

}  // namespace

const ForeignFormat& nubotsYamlFormat() {
  static const ForeignFormat format{
      {"nubots-yaml",
       "NUbots LookUpTable.yaml",
       6,
       6,
       6,
       ForeignAxisOrder::YSlowest,
       {{"white", {"white"}},
        {"green", {"green"}},
        {"orange", {"orange"}},
        {"yellow", {"yellow"}},
        {"cyan", {"cyan"}},
        {"magenta", {"magenta", "pink", "red"}}},
       false,
       {},
       0,
       {{'w', {0}}, {'g', {1}}, {'o', {2}}, {'y', {3}}, {'c', {4}}, {'m', {5}}, {'f', {0, 1}}},
       'u'},
      {"yaml", "yml"},
      decodeYaml,
      encodeYaml};
  return format;
}

}  // namespace ctab
