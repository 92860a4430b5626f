#include "ctab/formats/c64_format.h"

#include "byte_io.h"

namespace ctab {
namespace {

constexpr std::uint8_t kAmbiguousFlag = 0x80;

// B-Human's cell value -> our bitset; nullopt for values their format does not define.
std::optional<ClassBits> bitsOfValue(std::uint8_t value) {
  if (value == 0) return ClassBits{0};
  if (value <= kMaxClasses) return static_cast<ClassBits>(1u << (value - 1));
  if ((value & kAmbiguousFlag) && (value & ~kAmbiguousFlag))
    return static_cast<ClassBits>(value & ~kAmbiguousFlag);
  return std::nullopt;
}

}  // namespace

Result<TableDocument> decodeC64(const Bytes& bytes, const std::string& path,
                                const ClassSet* classes) {
  if (bytes.empty()) return fileError(path, "file is empty");
  detail::ByteReader r(bytes.data(), bytes.size());
  std::vector<ClassBits> cells;
  cells.reserve(kTableCells);
  while (true) {
    if (!r.has(4))
      return fileError(path, "truncated: ends after " + std::to_string(cells.size()) +
                                 " of 262144 cells, without the end marker");
    const std::size_t recordAt = r.offset();
    const std::uint32_t length = r.u32();
    if (length == 0) break;
    if (!r.has(1))
      return fileError(
          path, "truncated: the record at byte " + std::to_string(recordAt) + " has no class byte");
    const std::uint8_t value = r.u8();
    if (length > kTableCells - cells.size())
      return fileError(path, "run of " + std::to_string(length) + " cells at byte " +
                                 std::to_string(recordAt) + " overflows the table (" +
                                 std::to_string(cells.size()) + " of 262144 cells already filled)");
    const auto bits = bitsOfValue(value);
    if (!bits)
      return fileError(path, "unknown class value " + std::to_string(value) + " at byte " +
                                 std::to_string(recordAt + 4));
    cells.insert(cells.end(), length, *bits);
  }
  if (cells.size() != static_cast<std::size_t>(kTableCells))
    return fileError(path,
                     "end marker after only " + std::to_string(cells.size()) + " of 262144 cells");
  if (r.remaining() != 0)
    return fileError(path,
                     std::to_string(r.remaining()) + " unexpected bytes after the end marker");
  TableDocument doc{classes ? *classes : ClassSet::bhuman(), ColorTable(std::move(cells)), {}};
  if (const ClassBits unknown = unknownBits(doc))
    return fileError(path, "cells use class bits " + doc.classes.describe(unknown) +
                               " beyond the " + std::to_string(doc.classes.size()) +
                               " classes given");
  return doc;
}

Result<Bytes> encodeC64(const ColorTable& table, const std::string& path) {
  detail::ByteWriter w;
  const ClassBits* cells = table.data();
  for (std::uint32_t i = 0; i < kTableCells;) {
    const ClassBits bits = cells[i];
    std::uint32_t end = i + 1;
    while (end < kTableCells && cells[end] == bits)
      ++end;
    std::uint8_t value;
    if (bits == 0) {
      value = 0;
    } else if (!isAmbiguous(bits)) {
      int bit = 0;
      while (!(bits & (1u << bit)))
        ++bit;
      value = static_cast<std::uint8_t>(bit + 1);
    } else if (bits & kAmbiguousFlag) {
      return fileError(path, "cannot save as .c64: cell " + std::to_string(i) +
                                 " holds an ambiguous set with class bit 7, which B-Human's "
                                 "format cannot encode");
    } else {
      value = static_cast<std::uint8_t>(kAmbiguousFlag | bits);
    }
    w.u32(end - i);
    w.u8(value);
    i = end;
  }
  w.u32(0);
  return std::move(w.bytes());
}

}  // namespace ctab
