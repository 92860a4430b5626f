#include "ctab/formats/c64_format.h"

#include "byte_io.h"

namespace ctab {
namespace {

constexpr std::uint8_t kAmbiguousFlag = 0x80;
constexpr ClassBits kRobotBlue = 0x80;  // enum value 8: bit 7, the flag's own bit

int bitCount(unsigned v) {
  return __builtin_popcount(v);
}

// B-Human's cell value -> its classes (bit c-1 for enum value c); nullopt for values
// their format does not define. 0x80 with at most one other bit includes robotBlue:
// a set of one class alone is never written so.
std::optional<ClassBits> bitsOfValue(std::uint8_t value) {
  if (value == 0) return ClassBits{0};
  if (value <= kMaxClasses) return static_cast<ClassBits>(1u << (value - 1));
  if (!(value & kAmbiguousFlag)) return std::nullopt;
  const auto others = static_cast<ClassBits>(value & ~kAmbiguousFlag);
  return bitCount(others) <= 1 ? static_cast<ClassBits>(others | kRobotBlue) : others;
}

std::string plural(std::size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

Result<TableDocument> finishC64(std::vector<ClassBits> cells, const std::string& path,
                                const ClassSet* classes, const ImportOptions& options,
                                ConversionReport& out);

}  // namespace

const ForeignSpec& bhumanSpec() {
  static const ForeignSpec spec{"bhuman",
                                "B-Human .c64",
                                6,
                                6,
                                6,
                                ForeignAxisOrder::YSlowest,
                                {{"orange", {"orange"}},
                                 {"yellow", {"yellow"}},
                                 {"blue", {"blue"}},
                                 {"white", {"white"}},
                                 {"green", {"green"}},
                                 {"black", {"black"}},
                                 {"red", {"red"}},
                                 {"robotBlue", {"robotBlue"}}},
                                true,
                                {0x01, 0x02, 0x04, 0x08, 0x10, 0x20, 0x40, 0x80},
                                0,
                                {},
                                0,
                                "B-Human's 2009 code"};
  return spec;
}

Result<TableDocument> decodeC64(const Bytes& bytes, const std::string& path,
                                const ClassSet* classes, const ImportOptions& options,
                                ConversionReport* report, C64Reading reading) {
  if (bytes.empty()) return fileError(path, "file is empty");
  ConversionReport scratch;
  ConversionReport& out = report ? *report : scratch;
  const bool asTheRobot = reading == C64Reading::AsTheRobot;
  detail::ByteReader r(bytes.data(), bytes.size());
  std::vector<ClassBits> cells;
  cells.reserve(kTableCells);
  std::size_t emptyRuns = 0, clipped = 0, bareFlag = 0;
  // B-Human's loader stops once the runs cover the table: what follows (normally the
  // end marker) it never reads.
  while (cells.size() < static_cast<std::size_t>(kTableCells)) {
    if (!r.has(4))
      return fileError(path, "truncated: ends after " + std::to_string(cells.size()) +
                                 " of 262144 cells, inside a run record");
    const std::size_t recordAt = r.offset();
    const std::uint32_t length = r.u32();
    // A zero-length record with runs after it is a run the robot skips; with none
    // after it, the end marker come too soon.
    if (length == 0 && (!asTheRobot || r.remaining() < 1 + 5))
      return fileError(
          path, "end marker after only " + std::to_string(cells.size()) + " of 262144 cells");
    if (!r.has(1))
      return fileError(
          path, "truncated: the record at byte " + std::to_string(recordAt) + " has no class byte");
    const std::uint8_t value = r.u8();
    const auto bits = bitsOfValue(value);
    if (!bits)
      return fileError(path, "unknown class value " + std::to_string(value) + " at byte " +
                                 std::to_string(recordAt + 4));
    if (length == 0) {
      ++emptyRuns;
      continue;
    }
    std::size_t take = length;
    const bool bare = value == kAmbiguousFlag;
    if (length > kTableCells - cells.size()) {
      if (!asTheRobot)
        return fileError(path, "run of " + std::to_string(length) + " cells at byte " +
                                   std::to_string(recordAt) + " overflows the table (" +
                                   std::to_string(cells.size()) + " of 262144 cells already filled)");
      take = kTableCells - cells.size();  // the robot fills the table and stops
      clipped = length - take;
    }
    cells.insert(cells.end(), take, *bits);
    if (bare) bareFlag += take;
  }
  if (bareFlag > 0)
    out.warnings.push_back(path + ": " + plural(bareFlag, "cell holds", "cells hold") +
                           " a bare 0x80 (the ambiguous flag with no class), read as robotBlue, "
                           "whose bit the flag is; written back, they are robotBlue (value 8)");
  if (emptyRuns > 0)
    out.warnings.push_back(path + ": " + plural(emptyRuns, "run of no cells was", "runs of no cells were") +
                           " skipped, as B-Human's loader skips them");
  if (clipped > 0) {
    out.warnings.push_back(path + ": the last run reaches " + plural(clipped, "cell", "cells") +
                           " past the table's end; it was cut at the end, as B-Human's loader "
                           "cuts it");
    return finishC64(std::move(cells), path, classes, options, out);  // no end marker read
  }
  const std::size_t rest = r.remaining();
  const std::string loads = "; B-Human's loader reads it unchanged, and so did this one";
  if (rest == 0) {
    out.warnings.push_back(path + ": the end marker after the 262144 cells is missing" + loads);
  } else if (rest < 4) {
    out.warnings.push_back(path + ": the end marker is cut short (" + std::to_string(rest) +
                           " of its 4 bytes)" + loads);
  } else if (r.u32() != 0) {
    out.warnings.push_back(path + ": the " + plural(rest, "byte", "bytes") +
                           " after the 262144 cells are not the end marker" + loads);
  } else if (rest > 4) {
    out.warnings.push_back(path + ": " + plural(rest - 4, "byte follows", "bytes follow") +
                           " the end marker" + loads);
  }
  return finishC64(std::move(cells), path, classes, options, out);
}

std::string whyNotBHumanRuns(const Bytes& bytes) {
  detail::ByteReader r(bytes.data(), bytes.size());
  std::uint64_t cells = 0;
  std::size_t runs = 0, empty = 0;
  while (cells < kTableCells) {
    if (!r.has(5))
      return "its runs end after " + std::to_string(cells) + " of 262144 cells";
    const std::size_t at = r.offset();
    const std::uint32_t length = r.u32();
    const std::uint8_t value = r.u8();
    if (!bitsOfValue(value))
      return "the record at byte " + std::to_string(at) + " has class value " +
             std::to_string(value) + ", which B-Human's format does not define";
    ++runs;
    if (length == 0) {
      ++empty;
      continue;
    }
    if (length >= (kTableCells - cells) + kTableCells)
      return "the run at byte " + std::to_string(at) + " of " + std::to_string(length) +
             " cells covers the table's rest and the whole table again";
    cells += length;
  }
  if (empty * 2 > runs)
    return std::to_string(empty) + " of its " + std::to_string(runs) + " runs hold no cells";
  return {};
}

namespace {
// The decoded cells as a document: under the given names, or B-Human's classes.
Result<TableDocument> finishC64(std::vector<ClassBits> cells, const std::string& path,
                                const ClassSet* classes, const ImportOptions& options,
                                ConversionReport& out) {
  if (classes) {  // --classes: value c is our bit c-1 under the names given
    TableDocument doc{*classes, ColorTable(std::move(cells)), {}};
    if (const ClassBits unknown = unknownBits(doc))
      return fileError(path, "cells use class bits " + doc.classes.describe(unknown) +
                                 " beyond the " + std::to_string(doc.classes.size()) +
                                 " classes given");
    return doc;
  }
  auto doc = importForeign(bhumanSpec(), ForeignGrid{Bytes(cells.begin(), cells.end())}, options,
                           path, out);
  if (doc) doc->metadata.erase("imported-from");  // one of our own formats
  return doc;
}
}  // namespace

Result<Bytes> encodeC64(const TableDocument& doc, const std::string& path,
                        const ExportOptions& options, ConversionReport* report) {
  ConversionReport scratch;
  ConversionReport& out = report ? *report : scratch;
  // The 2009 robot matches cells against single classes only: ambiguous sets mean
  // nothing there (and values of 9 or more read out of bounds). The conversion drops
  // and maps first and then resolves the sets that are left, as every format does.
  auto grid = exportForeign(bhumanSpec(), doc, options, path, out);
  if (!grid) return grid.error();

  detail::ByteWriter w;
  std::size_t lostRobotBlue = 0;
  auto valueOf = [](ClassBits m) -> std::uint8_t {
    if (m == 0) return 0;
    if (!isAmbiguous(m)) return static_cast<std::uint8_t>(__builtin_ctz(m) + 1);
    return static_cast<std::uint8_t>(kAmbiguousFlag | (m & ~kRobotBlue));
  };
  const std::vector<std::uint8_t>& g = grid->cells;
  for (std::uint32_t i = 0; i < kTableCells;) {
    const std::uint8_t m = g[i];
    std::uint32_t end = i + 1;
    while (end < kTableCells && g[end] == m)
      ++end;
    const std::uint8_t value = valueOf(m);
    if ((m & kRobotBlue) && bitCount(m & ~kRobotBlue) >= 2) lostRobotBlue += end - i;
    w.u32(end - i);
    w.u8(value);
    i = end;
  }
  w.u32(0);
  if (lostRobotBlue > 0)
    out.warnings.push_back(path + ": " + plural(lostRobotBlue, "cell holds", "cells hold") +
                           " robotBlue with two or more other classes; B-Human's format cannot "
                           "say so and robotBlue is lost there");
  return std::move(w.bytes());
}

}  // namespace ctab
