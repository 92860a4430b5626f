#include "ctab/formats/ctab_format.h"

#include <algorithm>
#include <cstring>
#include <nlohmann/json.hpp>
#include <zlib.h>

#include "byte_io.h"

namespace ctab {
namespace {

using detail::ByteReader;
using detail::ByteWriter;

// "\x89CTAB\r\n\x1a": a high byte first, so no text file starts like this, then a
// CR LF and a ^Z that expose text-mode transfers (the idea of PNG's signature).
constexpr std::uint8_t kMagic[8] = {0x89, 'C', 'T', 'A', 'B', 0x0D, 0x0A, 0x1A};
constexpr std::size_t kHeaderSize = 16;  // magic, major, minor, file size
constexpr std::size_t kCrcSize = 4;
constexpr std::uint8_t kEncodingZlib = 1;

std::uint32_t tag(const char (&t)[5]) {
  return static_cast<std::uint32_t>(t[0]) | (static_cast<std::uint32_t>(t[1]) << 8) |
         (static_cast<std::uint32_t>(t[2]) << 16) | (static_cast<std::uint32_t>(t[3]) << 24);
}
std::string tagName(std::uint32_t t) {
  std::string s(4, ' ');
  for (int i = 0; i < 4; ++i) {
    const char c = static_cast<char>(t >> (8 * i));
    s[static_cast<std::size_t>(i)] = (c >= 32 && c < 127) ? c : '?';
  }
  return s;
}

std::uint32_t crc32Of(const std::uint8_t* data, std::size_t n) {
  return static_cast<std::uint32_t>(::crc32(::crc32(0L, Z_NULL, 0), data, static_cast<uInt>(n)));
}

void beginSection(ByteWriter& w, const char (&t)[5], std::size_t& lengthAt) {
  w.u32(tag(t));
  lengthAt = w.size();
  w.u32(0);
}
void endSection(ByteWriter& w, std::size_t lengthAt) {
  w.patchU32(lengthAt, static_cast<std::uint32_t>(w.size() - lengthAt - 4));
}

Result<ClassSet> readClasses(ByteReader r, const std::string& path) {
  auto truncated = [&] { return fileError(path, "damaged: class section is cut short"); };
  if (!r.has(1)) return truncated();
  const int count = r.u8();
  if (count > kMaxClasses)
    return fileError(path, "declares " + std::to_string(count) + " classes; at most " +
                               std::to_string(kMaxClasses) + " fit in a cell's byte");
  ClassSet classes;
  for (int i = 0; i < count; ++i) {
    if (!r.has(4)) return truncated();
    Rgb color;
    color.r = r.u8();
    color.g = r.u8();
    color.b = r.u8();
    const std::size_t nameLength = r.u8();
    if (!r.has(nameLength)) return truncated();
    Status added = classes.add({r.str(nameLength), color});
    if (!added) return fileError(path, "class " + std::to_string(i) + ": " + added.error().message);
  }
  return classes;
}

Result<Metadata> readMetadata(ByteReader r, const std::string& path) {
  const std::string text = r.str(r.remaining());
  auto json = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (!json.is_object()) return fileError(path, "damaged: metadata is not a JSON object");
  Metadata metadata;
  for (auto it = json.begin(); it != json.end(); ++it) {
    if (!it.value().is_string())
      return fileError(path, "damaged: metadata value of '" + it.key() + "' is not text");
    metadata[it.key()] = it.value().get<std::string>();
  }
  return metadata;
}

// A TNAM or TABL section's name and metadata; `r` is left at what follows.
Result<NamedTable> readNameAndMetadata(ByteReader& r, const std::string& path) {
  auto cut = [&] { return fileError(path, "damaged: a table section is cut short"); };
  if (!r.has(1)) return cut();
  const std::size_t nameLength = r.u8();
  if (!r.has(nameLength + 4)) return cut();
  NamedTable t;
  t.name = r.str(nameLength);
  const std::uint32_t metaLength = r.u32();
  if (!r.has(metaLength)) return cut();
  auto meta = readMetadata(ByteReader(r.here(), metaLength), path);
  if (!meta) return meta.error();
  t.metadata = std::move(meta.value());
  r.skip(metaLength);
  return t;
}

Result<ColorTable> readCells(ByteReader r, const std::string& path) {
  if (!r.has(8)) return fileError(path, "damaged: cell section is cut short");
  const int yBits = r.u8(), cbBits = r.u8(), crBits = r.u8();
  const int encoding = r.u8();
  const std::uint32_t cellCount = r.u32();
  if (yBits != kTableBitsPerChannel || cbBits != kTableBitsPerChannel ||
      crBits != kTableBitsPerChannel)
    return fileError(path, "unsupported table resolution of " + std::to_string(yBits) + "/" +
                               std::to_string(cbBits) + "/" + std::to_string(crBits) +
                               " bits for Y/Cb/Cr (this version reads 6/6/6)");
  if (encoding != kEncodingZlib)
    return fileError(path, "unsupported cell encoding " + std::to_string(encoding));
  if (cellCount != static_cast<std::uint32_t>(kTableCells))
    return fileError(path, "damaged: cell count " + std::to_string(cellCount) +
                               " does not match a 64x64x64 table");
  std::vector<ClassBits> cells(kTableCells);
  uLongf outLength = static_cast<uLongf>(cells.size());
  const int z = ::uncompress(cells.data(), &outLength, r.here(), static_cast<uLong>(r.remaining()));
  if (z != Z_OK || outLength != cells.size())
    return fileError(
        path, "damaged: compressed cells do not decode (zlib error " + std::to_string(z) + ")");
  return ColorTable(std::move(cells));
}

}  // namespace

namespace {

// The body of a CELL section, and of a TABL section after its name and metadata.
void writeCells(ByteWriter& w, const ColorTable& table) {
  w.u8(kTableBitsPerChannel);
  w.u8(kTableBitsPerChannel);
  w.u8(kTableBitsPerChannel);
  w.u8(kEncodingZlib);
  w.u32(static_cast<std::uint32_t>(kTableCells));
  uLongf packedLength = ::compressBound(kTableCells);
  std::vector<std::uint8_t> packed(packedLength);
  // Level 6: within 20% of level 9 on real tables at a quarter of the time.
  ::compress2(packed.data(), &packedLength, table.data(), kTableCells, 6);
  w.raw(packed.data(), packedLength);
}

void writeNameAndMetadata(ByteWriter& w, const NamedTable& t) {
  w.u8(static_cast<std::uint8_t>(t.name.size()));
  w.raw(t.name);
  const std::string json = t.metadata.empty() ? "{}" : nlohmann::json(t.metadata).dump();
  w.u32(static_cast<std::uint32_t>(json.size()));
  w.raw(json);
}

}  // namespace

namespace {

// SMPL: a JSON list of the clicks, each with the index of its table, its frame, place,
// radius, class (by name; "none") and its pixels' colours as [Y, Cb, Cr] triples.
nlohmann::json clicksToJson(const TableSet& set) {
  nlohmann::json list = nlohmann::json::array();
  for (std::size_t t = 0; t < set.tables.size(); ++t)
    for (const CalibrationClick& c : set.tables[t].clicks) {
      nlohmann::json colours = nlohmann::json::array();
      for (const Ycbcr& p : c.colours) colours.push_back({p.y, p.cb, p.cr});
      list.push_back({{"table", t},
                      {"frame", c.frame},
                      {"x", c.x},
                      {"y", c.y},
                      {"radius", c.radius},
                      {"class", c.classBit < 0 ? std::string("none") : set.classes.at(c.classBit).name},
                      {"colours", colours}});
    }
  return list;
}

// Reads SMPL into the set's tables; every field is checked, as the rest of the file.
Status readClicks(ByteReader& body, const std::string& path, TableSet& set) {
  nlohmann::json list;
  try {
    list = nlohmann::json::parse(std::string(reinterpret_cast<const char*>(body.here()), body.remaining()));
  } catch (const nlohmann::json::exception&) {
    return fileError(path, "damaged: the clicks (SMPL) are not JSON");
  }
  auto bad = [&](std::size_t i, const std::string& what) {
    return fileError(path, "damaged: click " + std::to_string(i) + " (SMPL): " + what);
  };
  if (!list.is_array()) return fileError(path, "damaged: the clicks (SMPL) are not a list");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const nlohmann::json& j = list[i];
    if (!j.is_object() || !j.contains("table") || !j["table"].is_number_unsigned() ||
        j["table"].get<std::size_t>() >= set.tables.size())
      return bad(i, "no table of the file");
    CalibrationClick c;
    if (!j.contains("frame") || !j["frame"].is_string()) return bad(i, "no frame");
    c.frame = j["frame"].get<std::string>();
    for (const char* key : {"x", "y", "radius"})
      if (!j.contains(key) || !j[key].is_number()) return bad(i, std::string("no ") + key);
    c.x = j["x"].get<double>();
    c.y = j["y"].get<double>();
    c.radius = j["radius"].get<double>();
    if (!j.contains("class") || !j["class"].is_string()) return bad(i, "no class");
    const std::string name = j["class"].get<std::string>();
    if (name == "none") {
      c.classBit = -1;
    } else if (auto bit = set.classes.indexOf(name)) {
      c.classBit = *bit;
    } else {
      return bad(i, "class '" + name + "' is not one of the file's");
    }
    if (!j.contains("colours") || !j["colours"].is_array()) return bad(i, "no colours");
    for (const nlohmann::json& p : j["colours"]) {
      if (!p.is_array() || p.size() != 3) return bad(i, "a colour is not three numbers");
      std::uint8_t v[3];
      for (int k = 0; k < 3; ++k) {
        if (!p[std::size_t(k)].is_number_unsigned() || p[std::size_t(k)].get<unsigned>() > 255)
          return bad(i, "a colour value is not 0-255");
        v[k] = std::uint8_t(p[std::size_t(k)].get<unsigned>());
      }
      c.colours.push_back({v[0], v[1], v[2]});
    }
    set.tables[j["table"].get<std::size_t>()].clicks.push_back(std::move(c));
  }
  return {};
}

}  // namespace

Bytes encodeCtabSet(const TableSet& set) {
  const bool named =
      set.tables.size() > 1 ||
      (!set.tables.empty() && (!set.tables[0].name.empty() || !set.tables[0].metadata.empty()));
  const bool clicked = std::any_of(set.tables.begin(), set.tables.end(),
                                   [](const NamedTable& t) { return !t.clicks.empty(); });
  ByteWriter w;
  w.raw(kMagic, sizeof kMagic);
  w.u16(kCtabMajorVersion);
  // A file of one unnamed table is exactly version 1.0; the minor says what is added.
  w.u16(clicked ? 2 : named ? 1 : 0);
  const std::size_t fileSizeAt = w.size();
  w.u32(0);

  std::size_t lengthAt;
  beginSection(w, "CLAS", lengthAt);
  w.u8(static_cast<std::uint8_t>(set.classes.size()));
  for (const BaseClass& c : set.classes.all()) {
    w.u8(c.color.r);
    w.u8(c.color.g);
    w.u8(c.color.b);
    w.u8(static_cast<std::uint8_t>(c.name.size()));
    w.raw(c.name);
  }
  endSection(w, lengthAt);

  if (!set.metadata.empty()) {
    beginSection(w, "META", lengthAt);
    w.raw(nlohmann::json(set.metadata).dump());
    endSection(w, lengthAt);
  }

  // The first table where a 1.0 reader looks for the file's one table.
  beginSection(w, "CELL", lengthAt);
  writeCells(w, set.tables.empty() ? ColorTable() : set.tables[0].table);
  endSection(w, lengthAt);
  if (named) {
    beginSection(w, "TNAM", lengthAt);
    writeNameAndMetadata(w, set.tables[0]);
    endSection(w, lengthAt);
    for (std::size_t i = 1; i < set.tables.size(); ++i) {
      beginSection(w, "TABL", lengthAt);
      writeNameAndMetadata(w, set.tables[i]);
      writeCells(w, set.tables[i].table);
      endSection(w, lengthAt);
    }
  }

  if (clicked) {
    beginSection(w, "SMPL", lengthAt);
    w.raw(clicksToJson(set).dump());
    endSection(w, lengthAt);
  }

  beginSection(w, "END ", lengthAt);
  endSection(w, lengthAt);

  w.patchU32(fileSizeAt, static_cast<std::uint32_t>(w.size() + kCrcSize));
  w.u32(crc32Of(w.bytes().data(), w.size()));
  return std::move(w.bytes());
}

Bytes encodeCtab(const TableDocument& doc) {
  return encodeCtabSet(setOf(doc));
}

Result<TableSet> decodeCtabSet(const Bytes& bytes, const std::string& path) {
  if (bytes.empty()) return fileError(path, "file is empty");
  const std::size_t magicSeen = std::min(bytes.size(), sizeof kMagic);
  if (std::memcmp(bytes.data(), kMagic, magicSeen) != 0)
    return fileError(path, "not a Colortable Studio table (wrong magic number)");
  if (bytes.size() < kHeaderSize)
    return fileError(path, "truncated: " + std::to_string(bytes.size()) +
                               " bytes, shorter than the 16-byte header");
  ByteReader header(bytes.data() + sizeof kMagic, kHeaderSize - sizeof kMagic);
  const std::uint16_t major = header.u16();
  const std::uint16_t minor = header.u16();
  const std::uint32_t declaredSize = header.u32();
  if (major > kCtabMajorVersion)
    return fileError(path, "format version " + std::to_string(major) + "." + std::to_string(minor) +
                               " is newer than this program reads (" +
                               std::to_string(kCtabMajorVersion) + ".x); update Colortable Studio");
  if (major == 0) return fileError(path, "unknown format version 0");
  if (bytes.size() < declaredSize)
    return fileError(path, "truncated: " + std::to_string(bytes.size()) + " of " +
                               std::to_string(declaredSize) + " bytes");
  if (bytes.size() > declaredSize || declaredSize < kHeaderSize + kCrcSize)
    return fileError(path, "damaged: file is " + std::to_string(bytes.size()) +
                               " bytes but its header says " + std::to_string(declaredSize));
  const std::size_t bodyEnd = bytes.size() - kCrcSize;
  ByteReader crcReader(bytes.data() + bodyEnd, kCrcSize);
  const std::uint32_t storedCrc = crcReader.u32();
  const std::uint32_t actualCrc = crc32Of(bytes.data(), bodyEnd);
  if (storedCrc != actualCrc) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "damaged: CRC-32 mismatch (stored %08x, computed %08x)",
                  storedCrc, actualCrc);
    return fileError(path, buf);
  }

  // The CRC holds, so what follows is what a writer wrote; a section table that
  // does not add up is a writer's bug, still reported rather than trusted.
  ByteReader r(bytes.data() + kHeaderSize, bodyEnd - kHeaderSize);
  std::optional<ClassSet> classes;
  std::optional<Metadata> metadata;
  std::optional<ColorTable> table;
  std::optional<NamedTable> firstName;  // TNAM: the first table's name and metadata
  std::vector<NamedTable> more;         // TABL: the further tables
  std::optional<ByteReader> clicks;     // SMPL: read once the tables are known
  bool ended = false;
  while (!ended) {
    if (!r.has(8)) return fileError(path, "damaged: section table ends without an END section");
    const std::uint32_t sectionTag = r.u32();
    const std::uint32_t length = r.u32();
    if (!r.has(length))
      return fileError(path, "damaged: section " + tagName(sectionTag) + " runs past the end");
    ByteReader body(r.here(), length);
    r.skip(length);
    if (sectionTag == tag("CLAS")) {
      auto read = readClasses(body, path);
      if (!read) return read.error();
      classes = std::move(read.value());
    } else if (sectionTag == tag("META")) {
      auto read = readMetadata(body, path);
      if (!read) return read.error();
      metadata = std::move(read.value());
    } else if (sectionTag == tag("CELL")) {
      auto read = readCells(body, path);
      if (!read) return read.error();
      table = std::move(read.value());
    } else if (sectionTag == tag("TNAM") || sectionTag == tag("TABL")) {
      auto named = readNameAndMetadata(body, path);
      if (!named) return named.error();
      if (sectionTag == tag("TNAM")) {
        firstName = std::move(named.value());
      } else {
        auto cells = readCells(body, path);
        if (!cells) return cells.error();
        named->table = std::move(cells.value());
        more.push_back(std::move(named.value()));
      }
    } else if (sectionTag == tag("SMPL")) {
      clicks = body;
    } else if (sectionTag == tag("END ")) {
      ended = true;
    }
    // Unknown sections come from a newer minor version: skipped by design.
  }
  if (!classes) return fileError(path, "damaged: no class section (CLAS)");
  if (!table) return fileError(path, "damaged: no cell section (CELL)");
  if (!more.empty() && !firstName)
    return fileError(path, "damaged: tables without a first name (TNAM)");
  TableSet set{std::move(*classes), metadata.value_or(Metadata{}), {}};
  NamedTable first = firstName.value_or(NamedTable{});
  if (!first.name.empty())
    if (auto bad = invalidTableName(TableSet{}, first.name))
      return fileError(path, "damaged: " + *bad);
  first.table = std::move(*table);
  set.tables.push_back(std::move(first));
  for (NamedTable& t : more) {
    if (auto bad = invalidTableName(set, t.name)) return fileError(path, "damaged: " + *bad);
    set.tables.push_back(std::move(t));
  }
  if (set.tables.size() > 1 && set.tables[0].name.empty())
    return fileError(path, "damaged: the first of several tables has no name");
  if (clicks)
    if (Status read = readClicks(*clicks, path, set); !read) return read.error();
  for (const NamedTable& t : set.tables)
    if (const ClassBits unknown = unknownBits({set.classes, t.table, {}}))
      return fileError(path, "cells" + (t.name.empty() ? std::string() : " of table " + t.name) +
                                 " use class bits " + set.classes.describe(unknown) + " but only " +
                                 std::to_string(set.classes.size()) + " classes are defined");
  return set;
}

Result<TableDocument> decodeCtab(const Bytes& bytes, const std::string& path) {
  auto set = decodeCtabSet(bytes, path);
  if (!set) return set.error();
  return documentOf(set.value(), 0);
}

}  // namespace ctab
