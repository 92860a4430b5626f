// rUNSWift's NNMC tables (spec section 5): 128^3 bytes in [Cr][Cb][Y] order, bzip2-
// compressed by their tool (`*.nnmc.bz2`, magic "BZh") or raw on the robot; the empty
// value is 9, not 0.
#include <bzlib.h>

#include "ctab/formats/foreign_formats.h"

namespace ctab {
namespace {

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

std::string bzipProblem(int code) {
  switch (code) {
    case BZ_DATA_ERROR:
      return "its bzip2 data is damaged (checksum or structure)";
    case BZ_DATA_ERROR_MAGIC:
      return "its bzip2 header is damaged";
    case BZ_UNEXPECTED_EOF:
      return "its bzip2 stream is cut short";
    case BZ_MEM_ERROR:
      return "not enough memory to decompress it";
    default:
      return "bzip2 failed with code " + std::to_string(code);
  }
}

Result<ForeignGrid> decodeNnmc(const Bytes& bytes, const std::string& path,
                               const ForeignSpec& spec) {
  if (bytes.size() < 3 || bytes[0] != 'B' || bytes[1] != 'Z' || bytes[2] != 'h')
    return detail::decodeRawGrid(bytes, path, spec);
  const auto cells = static_cast<unsigned>(spec.cellCount());
  // One byte more than a table: a stream that fills it holds too much.
  std::vector<char> out(cells + 1);
  unsigned size = cells + 1;
  std::vector<char> in(bytes.begin(), bytes.end());
  const int rc = BZ2_bzBuffToBuffDecompress(out.data(), &size, in.data(),
                                            static_cast<unsigned>(in.size()), 0, 0);
  if (rc == BZ_OUTBUFF_FULL)
    return fileError(path, "decompresses to more than " + std::to_string(cells) + " bytes; " +
                               spec.title + " has exactly " + std::to_string(cells));
  if (rc != BZ_OK) return fileError(path, bzipProblem(rc));
  if (size != cells)
    return fileError(path, "decompresses to " + std::to_string(size) + " bytes; " + spec.title +
                               " has exactly " + std::to_string(cells));
  return ForeignGrid{Bytes(out.begin(), out.begin() + cells)};
}

// Raw, or bzip2 at level 9 (as their tool writes) when the name ends in .bz2.
Result<Bytes> encodeNnmc(const ForeignGrid& grid, const std::string& path, const ForeignSpec&) {
  if (!endsWith(path, ".bz2") && !endsWith(path, ".BZ2")) return grid.cells;
  std::vector<char> in(grid.cells.begin(), grid.cells.end());
  // bzip2's bound: the input plus 1% plus 600 bytes.
  unsigned size = static_cast<unsigned>(in.size() + in.size() / 100 + 601);
  std::vector<char> out(size);
  const int rc = BZ2_bzBuffToBuffCompress(out.data(), &size, in.data(),
                                          static_cast<unsigned>(in.size()), 9, 0, 0);
  if (rc != BZ_OK) return fileError(path, bzipProblem(rc));
  return Bytes(out.begin(), out.begin() + size);
}

}  // namespace

const ForeignFormat& runswiftFormat() {
  static const ForeignFormat format{{"runswift",
                                     "rUNSWift .nnmc",
                                     7,
                                     7,
                                     7,
                                     ForeignAxisOrder::CrSlowest,
                                     {{"ball", {"orange"}},
                                      {"blue", {"blue", "skyblue"}},
                                      {"goal_yellow", {"yellow"}},
                                      {"unused", {"unused"}},
                                      {"robot_red", {"red", "pink", "magenta"}},
                                      {"field_green", {"green"}},
                                      {"white", {"white"}},
                                      {"black", {"black"}},
                                      {"background", {"background"}},
                                      {"body_part", {"body_part"}}},
                                     false,
                                     {},
                                     0,
                                     {{0, {0}},
                                      {1, {1}},
                                      {2, {2}},
                                      {3, {3}},
                                      {4, {4}},
                                      {5, {5}},
                                      {6, {6}},
                                      {7, {7}},
                                      {8, {8}},
                                      {10, {9}}},
                                     9},
                                    {"nnmc.bz2", "nnmc"},
                                    decodeNnmc,
                                    encodeNnmc};
  return format;
}

}  // namespace ctab
