// NaoTH / Berlin United ColorTable64 (spec section 7): 64^3 raw bytes (our geometry),
// values of ColorClasses::Color; 11 is yellowOrange, the pair yellow|orange. Shares
// the .c64 extension with B-Human's run-length files: table_io.cpp tells them apart
// by the whole file (whyNotNaothTable here, whyNotBHumanRuns there).
#include <cstdio>

#include "ctab/formats/foreign_formats.h"

namespace ctab {

namespace {
constexpr std::uint8_t kLastNaothValue = 11;  // yellowOrange
std::string bytesWord(std::size_t n) {
  return std::to_string(n) + (n == 1 ? " byte" : " bytes");
}
}  // namespace

std::string whyNotNaothTable(const Bytes& bytes) {
  const std::size_t cells = kTableCells, size = bytes.size();
  if (size + kNaothSizeSlack < cells || size > cells + kNaothSizeSlack)
    return "it has " + std::to_string(size) + " bytes, not 262144";
  for (std::size_t i = 0; i < std::min(size, cells); ++i)
    if (bytes[i] > kLastNaothValue)
      return "byte " + std::to_string(i) + " holds " + std::to_string(bytes[i]) +
             ", beyond NaoTH's values 0-11";
  return {};
}

Bytes mendNaothSize(const Bytes& bytes, const std::string& path, std::vector<std::string>& warnings) {
  const std::size_t cells = kTableCells;
  if (bytes.size() == cells) return bytes;
  if (bytes.size() < cells) {
    const std::size_t missing = cells - bytes.size();
    warnings.push_back(path + ": " + bytesWord(missing) + " short of NaoTH's 262144: read as a "
                       "NaoTH table whose last " +
                       (missing == 1 ? std::string("cell is") : std::to_string(missing) + " cells are") +
                       " missing (left empty)");
    Bytes whole = bytes;
    whole.resize(cells, 0);
    return whole;
  }
  std::string extra;
  for (std::size_t i = cells; i < bytes.size() && i < cells + 4; ++i) {
    char hex[8];
    std::snprintf(hex, sizeof hex, "%s%02x", extra.empty() ? "" : " ", bytes[i]);
    extra += hex;
  }
  if (bytes.size() > cells + 4) extra += " ...";
  warnings.push_back(path + ": " + bytesWord(bytes.size() - cells) + " after NaoTH's 262144 (" +
                     extra + "): read as a NaoTH table, the bytes after its cells ignored");
  return Bytes(bytes.begin(), bytes.begin() + std::ptrdiff_t(cells));
}

const ForeignFormat& naothFormat() {
  static const ForeignFormat format{{"naoth",
                                     "NaoTH colortable.c64",
                                     6,
                                     6,
                                     6,
                                     ForeignAxisOrder::YSlowest,
                                     {{"orange", {"orange"}},
                                      {"yellow", {"yellow"}},
                                      {"skyblue", {"skyblue"}},
                                      {"white", {"white"}},
                                      {"red", {"red"}},
                                      {"blue", {"blue"}},
                                      {"green", {"green"}},
                                      {"black", {"black"}},
                                      {"pink", {"pink"}},
                                      {"gray", {"gray"}}},
                                     false,
                                     {},
                                     0,
                                     {{1, {0}},
                                      {2, {1}},
                                      {3, {2}},
                                      {4, {3}},
                                      {5, {4}},
                                      {6, {5}},
                                      {7, {6}},
                                      {8, {7}},
                                      {9, {8}},
                                      {10, {9}},
                                      {11, {1, 0}}},
                                     0},
                                    {"c64"},
                                    detail::decodeRawGrid,
                                    detail::encodeRawGrid};
  return format;
}

}  // namespace ctab
