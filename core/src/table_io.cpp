#include "ctab/table_io.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <filesystem>

#include "ctab/file_io.h"
#include "ctab/formats/c64_format.h"
#include "ctab/formats/cdt_format.h"
#include "ctab/formats/ctab_format.h"
#include "ctab/formats/raw_format.h"

namespace ctab {
namespace {

// The calibrate mode's clicks name their frames relative to the .ctab's folder in the
// file, so that a calibration moved with its frames to another laptop goes on; in
// memory they are absolute, as the editor opens frames.
std::filesystem::path folderOf(const std::string& tablePath) {
  std::error_code ec;
  const std::filesystem::path absolute = std::filesystem::absolute(tablePath, ec);
  return (ec ? std::filesystem::path(tablePath) : absolute).parent_path().lexically_normal();
}

void clickFramesRelativeTo(std::vector<CalibrationClick>& clicks, const std::filesystem::path& folder) {
  for (CalibrationClick& c : clicks) {
    const std::filesystem::path frame(c.frame);
    if (!frame.is_absolute()) continue;
    const std::filesystem::path relative = frame.lexically_normal().lexically_relative(folder);
    if (!relative.empty()) c.frame = relative.generic_string();
  }
}

void resolveClickFrames(std::vector<CalibrationClick>& clicks, const std::filesystem::path& folder) {
  for (CalibrationClick& c : clicks)
    if (!c.frame.empty() && !std::filesystem::path(c.frame).is_absolute())
      c.frame = (folder / c.frame).lexically_normal().string();
}

void resolveClickFrames(TableSet& set, const std::string& tablePath) {
  const std::filesystem::path folder = folderOf(tablePath);
  for (NamedTable& t : set.tables) resolveClickFrames(t.clicks, folder);
}


std::string lowerExtension(const std::string& path) {
  const auto slash = path.find_last_of('/');
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

}  // namespace

namespace {

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// The foreign format whose extension ends the path (longest endings first).
const ForeignFormat* foreignByExtension(const std::string& path) {
  const std::string name = lower(path);
  for (const ForeignFormat* f : foreignFormats())
    for (const std::string& ext : f->extensions)
      if (f != &naothFormat() && endsWith(name, "." + ext)) return f;
  return nullptr;
}

// Whether metadata holds more than the stamps every save and import set (those are no
// user's notes, not worth a warning when a format drops them).
bool hasNotes(const Metadata& metadata) {
  return std::any_of(metadata.begin(), metadata.end(), [](const auto& kv) {
    return kv.first != "created" && kv.first != "imported-from";
  });
}

const char* kKnownExtensions =
    "expected .ctab, .c64, .raw, .cdt, .xml, .lut, .yaml, .nnmc(.bz2), .col or .mtb";

}  // namespace

std::optional<TableFormat> formatFromPath(const std::string& path) {
  const std::string ext = lowerExtension(path);
  if (ext == "ctab") return TableFormat::Ctab;
  if (ext == "c64") return TableFormat::C64;
  if (ext == "raw") return TableFormat::Raw;
  if (ext == "cdt") return TableFormat::Cdt;
  if (foreignByExtension(path)) return TableFormat::Foreign;
  return std::nullopt;
}

const char* formatName(TableFormat format) {
  switch (format) {
    case TableFormat::Ctab:
      return "Colortable Studio .ctab";
    case TableFormat::C64:
      return "B-Human .c64";
    case TableFormat::Raw:
      return "raw 262144-byte table";
    case TableFormat::Cdt:
      return "colour detection table .cdt";
    case TableFormat::Foreign:
      return "another team's table";
  }
  return "?";
}

std::string FileFormat::name() const {
  switch (kind) {
    case TableFormat::Ctab:
      return "ctab";
    case TableFormat::C64:
      return "bhuman";
    case TableFormat::Raw:
      return "raw";
    case TableFormat::Cdt:
      return "cdt";
    case TableFormat::Foreign:
      return foreign->spec.name;
  }
  return "?";
}

std::string FileFormat::title() const {
  return kind == TableFormat::Foreign ? foreign->spec.title : formatName(kind);
}

std::vector<std::string> formatNames() {
  std::vector<std::string> names{"ctab", "bhuman", "raw", "cdt"};
  for (const ForeignFormat* f : foreignFormats())
    names.push_back(f->spec.name);
  return names;
}

Result<FileFormat> resolveFormat(const std::string& path, const std::string& forced) {
  if (!forced.empty()) {
    for (TableFormat f : {TableFormat::Ctab, TableFormat::C64, TableFormat::Raw, TableFormat::Cdt})
      if (FileFormat{f, nullptr}.name() == forced || (forced == "c64" && f == TableFormat::C64))
        return FileFormat{f, nullptr};
    if (const ForeignFormat* f = foreignFormatNamed(forced))
      return FileFormat{TableFormat::Foreign, f};
    std::string all;
    for (const auto& n : formatNames())
      all += (all.empty() ? "" : ", ") + n;
    return Error{"--format " + forced + ": unknown format (one of " + all + ")"};
  }
  const auto kind = formatFromPath(path);
  if (!kind) return fileError(path, std::string("unknown table format (") + kKnownExtensions + ")");
  if (*kind == TableFormat::Foreign) return FileFormat{*kind, foreignByExtension(path)};
  return FileFormat{*kind, nullptr};
}

namespace {

// A .c64 is B-Human's runs or NaoTH's one byte a cell, and neither its name nor its
// size tells (B-Human's 5-byte records plus the 4-byte end marker leave the same
// remainder mod 5 as 262,144): the whole file decides. B-Human's as its writer makes
// them; else NaoTH's when its bytes are NaoTH's values and the runs make no sense (or
// it is exactly NaoTH's size); else B-Human's, mended as the robot mends them; else
// neither, both readings named.
Result<FileFormat> settleC64(const FileFormat& format, const Bytes& bytes, const std::string& path) {
  if (format.kind != TableFormat::C64 || bytes.empty()) return format;
  if (decodeC64(bytes, path, nullptr, {}, nullptr, C64Reading::Exact).ok()) return format;
  const std::string notRuns = whyNotBHumanRuns(bytes), notNaoth = whyNotNaothTable(bytes);
  const FileFormat naoth{TableFormat::Foreign, &naothFormat()};
  if (notNaoth.empty() && (!notRuns.empty() || bytes.size() == std::size_t(kTableCells)))
    return naoth;
  if (notRuns.empty()) return format;
  return fileError(path, "neither B-Human's runs (" + notRuns + ") nor a NaoTH table (" +
                             notNaoth + ")");
}

}  // namespace

namespace {

// Class names given for a file (--classes) must name every bit its cells use.
Status classesNameEveryBit(const TableDocument& doc, const std::string& path) {
  if (const ClassBits unknown = unknownBits(doc))
    return fileError(path, "cells use class bits " + doc.classes.describe(unknown) + " but only " +
                               std::to_string(doc.classes.size()) + " classes are named");
  return {};
}

// A .raw holds bits, not names: say which were assumed, and when the bits look like
// an UPennalizers table's, say how to read it as one. Their layouts are the same; what
// tells them apart is where the cells of a bit lie in colour space. UPenn's 0x08 is
// the field (green: Cb and Cr low) where the defaults' 0x08 is red (Cr high), and its
// 0x10 is white (neutral chroma) where the defaults' is blue (Cb high); UPenn uses no
// 0x40 or 0x80. (Which class has the most cells does not tell: in 16 of UPennalizers'
// 20 tables white outnumbers the field.)
bool looksLikeUpenn(const ColorTable& table) {
  std::array<double, kMaxClasses> cbSum{}, crSum{};
  std::array<std::uint32_t, kMaxClasses> cells{};
  ClassBits used = 0;
  for (std::uint32_t i = 0; i < std::uint32_t(kTableCells); ++i) {
    const ClassBits v = table.cell(i);
    if (!v) continue;
    used = static_cast<ClassBits>(used | v);
    const CellCoord c = cellCoord(i);
    for (int b = 0; b < kMaxClasses; ++b)
      if (v >> b & 1) ++cells[std::size_t(b)], cbSum[std::size_t(b)] += c.cb, crSum[std::size_t(b)] += c.cr;
  }
  if (!used || (used & 0xC0) || (!cells[3] && !cells[4])) return false;
  const auto mean = [&](const std::array<double, kMaxClasses>& sum, int b) {
    return sum[std::size_t(b)] / cells[std::size_t(b)];
  };
  // Chroma cells run 0-63, 32 the neutral 128.
  const bool fieldAt3 = !cells[3] || (mean(cbSum, 3) < 32 && mean(crSum, 3) < 28);
  const bool whiteAt4 = !cells[4] || mean(cbSum, 4) < 40;
  return fieldAt3 && whiteAt4;
}

void noteAssumedRawNames(const TableDocument& doc, const std::string& path,
                         ConversionReport& report) {
  std::string names;
  for (const BaseClass& c : doc.classes.all()) names += (names.empty() ? "" : ", ") + c.name;
  report.warnings.push_back(path + ": a .raw table names no classes; read with the default ones, "
                            "bit 0 first: " + names + " (give the right ones with --classes)");
  if (looksLikeUpenn(doc.table))
    report.warnings.push_back(
        path + ": its bits look like an UPennalizers table's (0x08's cells are green, UPenn's "
               "field, where the defaults have red; 0x10's are not blue; no 0x40 or 0x80): read "
               "it with --format upenn if it is one");
}

Result<TableDocument> decodeByFormat(const FileFormat& format, const std::string& path,
                                     const Bytes& bytes, const LoadOptions& options,
                                     ConversionReport& report) {
  switch (format.kind) {
    case TableFormat::Ctab: {
      auto set = decodeCtabSet(bytes, path);
      if (!set) return set.error();
      resolveClickFrames(set.value(), path);
      return tableNamed(set.value(), options.table, path);
    }
    case TableFormat::C64:  // settleC64 has named both readings of a file that is neither
      return decodeC64(bytes, path, options.classes ? &*options.classes : nullptr, options.import,
                       &report);
    case TableFormat::Raw: {
      auto doc = decodeRaw(bytes, path, options.classes.value_or(ClassSet::defaults()));
      if (doc && !options.classes) noteAssumedRawNames(doc.value(), path, report);
      return doc;
    }
    case TableFormat::Cdt: {
      auto parsed = parseCdt(std::string(bytes.begin(), bytes.end()), path);
      if (!parsed) return parsed.error();
      return TableDocument{parsed->cdt.classes(), parsed->cdt.rasterize(), parsed->metadata};
    }
    case TableFormat::Foreign: {
      const ForeignFormat& f = *format.foreign;
      if (&f == &naothFormat() && bytes.size() != std::size_t(kTableCells) &&
          whyNotNaothTable(bytes).empty()) {
        const Bytes whole = mendNaothSize(bytes, path, report.warnings);
        return decodeByFormat(format, path, whole, options, report);
      }
      auto grid = f.decode(bytes, path, f.spec);
      if (!grid) return grid.error();
      return importForeign(f.spec, grid.value(), options.import, path, report);
    }
  }
  return fileError(path, "unknown table format");
}

}  // namespace

Result<TableDocument> loadTable(const std::string& path, const LoadOptions& options) {
  if (!formatFromPath(path) && options.format.empty())
    return fileError(path, std::string("unknown table format (") + kKnownExtensions + ")");
  auto bytes = readFileBytes(path, kMaxTableFileBytes);
  if (!bytes) return bytes.error();
  auto format = resolveFormat(path, options.format);
  if (!format) return format.error();
  if (options.format.empty()) {
    format = settleC64(format.value(), bytes.value(), path);
    if (!format) return format.error();
  }
  if (!options.table.empty() && format->kind != TableFormat::Ctab)
    return fileError(
        path, "holds one table; a table name (" + options.table + ") picks one of a .ctab's");
  if (options.formatRead) *options.formatRead = format.value();
  ConversionReport scratch;
  ConversionReport& report = options.report ? *options.report : scratch;
  auto doc = decodeByFormat(format.value(), path, bytes.value(), options, report);
  if (!doc || !options.classes) return doc;
  // The given names replace the file's own; they must name every bit in use.
  doc->classes = *options.classes;
  if (const Status named = classesNameEveryBit(doc.value(), path); !named) return named.error();
  return doc;
}

Result<EncodedTable> encodeTable(const std::string& path, const TableDocument& doc,
                                 const SaveOptions& options) {
  const auto format = resolveFormat(path, options.format);
  if (!format) return format.error();
  ConversionReport scratch;
  ConversionReport& report = options.report ? *options.report : scratch;
  SaveWarnings warnings;
  Bytes bytes;
  switch (format->kind) {
    case TableFormat::Foreign: {
      const ForeignFormat& f = *format->foreign;
      auto grid = exportForeign(f.spec, doc, options.exportOptions, path, report);
      if (!grid) return grid.error();
      auto encoded = f.encode(grid.value(), path, f.spec);
      if (!encoded) return encoded.error();
      bytes = std::move(encoded.value());
      warnings.insert(warnings.end(), report.warnings.begin(), report.warnings.end());
      if (hasNotes(doc.metadata))
        warnings.push_back(path + ": " + f.spec.title + " keeps no metadata");
      break;
    }
    case TableFormat::Ctab: {
      TableDocument relative = doc;
      clickFramesRelativeTo(relative.clicks, folderOf(path));
      bytes = encodeCtab(relative);
      break;
    }
    case TableFormat::C64: {
      auto encoded = encodeC64(doc, path, options.exportOptions, &report);
      if (!encoded) return encoded.error();
      bytes = std::move(encoded.value());
      warnings.insert(warnings.end(), report.warnings.begin(), report.warnings.end());
      if (hasNotes(doc.metadata)) warnings.push_back(path + ": .c64 keeps no metadata");
      break;
    }
    case TableFormat::Raw:
      bytes = encodeRaw(doc.table);
      warnings.push_back(path + ": .raw keeps no class names (" +
                         doc.classes.describe(doc.classes.validBits()) +
                         "; give them with --classes when reading it)");
      if (!doc.metadata.empty()) warnings.push_back(path + ": .raw keeps no metadata");
      break;
    case TableFormat::Cdt: {
      const CdtDocument cdt{ColorDetectionTable::fromTable(doc.table, doc.classes), doc.metadata};
      const std::size_t lost = diff(doc.table, cdt.cdt.rasterize()).size();
      if (lost > 0)
        warnings.push_back(path + ": the table is not one rectangle per class and Y level; " +
                           std::to_string(lost) + " cells differ in the saved rectangles");
      const std::string text = formatCdt(cdt);
      bytes.assign(text.begin(), text.end());
      break;
    }
  }
  return EncodedTable{std::move(bytes), std::move(warnings)};
}

Result<SaveWarnings> saveTable(const std::string& path, const TableDocument& doc,
                               const SaveOptions& options) {
  auto encoded = encodeTable(path, doc, options);
  if (!encoded) return encoded.error();
  Status written = writeFileAtomically(path, encoded->bytes);
  if (!written) return written.error();
  return std::move(encoded->warnings);
}

Result<TableSet> loadTableSet(const std::string& path, const LoadOptions& options) {
  const auto format = resolveFormat(path, options.format);
  if (format && format->kind == TableFormat::Ctab) {
    // Read once, as the set it is (loadTable() would decode it to pick one table).
    auto bytes = readFileBytes(path, kMaxTableFileBytes);
    if (!bytes) return bytes.error();
    if (options.formatRead) *options.formatRead = format.value();
    auto set = decodeCtabSet(bytes.value(), path);
    if (set) resolveClickFrames(set.value(), path);
    if (!set || !options.classes) return set;
    // The given names replace the file's own, as loadTable() does for one table.
    set->classes = *options.classes;
    for (std::size_t i = 0; i < set->tables.size(); ++i)
      if (const Status named = classesNameEveryBit(documentOf(set.value(), i), path); !named)
        return named.error();
    return set;
  }
  LoadOptions first = options;
  first.table.clear();
  auto doc = loadTable(path, first);
  if (!doc) return doc.error();
  return setOf(doc.value());
}

const ForeignSpec* foreignSpecOf(const FileFormat& format) {
  if (format.kind == TableFormat::Foreign) return &format.foreign->spec;
  if (format.kind == TableFormat::C64) return &bhumanSpec();
  return nullptr;
}

Result<std::size_t> tableIndex(const std::vector<std::string>& names, const std::string& name,
                               const std::string& path) {
  if (names.empty()) return fileError(path, "holds no table");
  if (name.empty()) return std::size_t{0};
  if (names.size() == 1 && names[0].empty())
    return fileError(path, "holds one table; a table name (" + name + ") picks one of a .ctab's");
  std::string list;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return i;
    list += (list.empty() ? "" : ", ") + names[i];
  }
  return fileError(path, "has no table '" + name + "' (its tables: " + list + ")");
}

Result<TableDocument> tableNamed(const TableSet& set, const std::string& name,
                                 const std::string& path) {
  std::vector<std::string> names;
  for (const NamedTable& t : set.tables) names.push_back(t.name);
  auto index = tableIndex(names, name, path);
  if (!index) return index.error();
  return documentOf(set, index.value());
}

Result<SaveWarnings> saveTableSet(const std::string& path, const TableSet& set,
                                  const SaveOptions& options) {
  if (set.tables.empty()) return fileError(path, "a table set without tables cannot be saved");
  const auto format = resolveFormat(path, options.format);
  if (!format) return format.error();
  if (format->kind != TableFormat::Ctab) {
    if (set.tables.size() > 1)
      return fileError(path, format->title() + " holds one table; this set has " +
                                 std::to_string(set.tables.size()) + " (" + set.names() +
                                 "): pick one");
    return saveTable(path, documentOf(set, 0), options);
  }
  if (set.tables.size() > 1 || !set.tables[0].name.empty()) {  // a set's one table may be unnamed
    TableSet seen;
    for (const NamedTable& t : set.tables) {
      if (auto bad = invalidTableName(seen, t.name)) return fileError(path, *bad);
      seen.tables.push_back({t.name, {}, {}});
    }
  }
  TableSet relative = set;
  for (NamedTable& t : relative.tables) clickFramesRelativeTo(t.clicks, folderOf(path));
  Status written = writeFileAtomically(path, encodeCtabSet(relative));
  if (!written) return written.error();
  return SaveWarnings{};
}

std::pair<std::string, std::string> splitTableSpec(const std::string& spec) {
  const auto colon = spec.rfind(':');
  std::error_code ec;
  if (colon == std::string::npos || std::filesystem::exists(spec, ec)) return {spec, ""};
  return {spec.substr(0, colon), spec.substr(colon + 1)};
}

Result<CdtDocument> loadCdt(const std::string& path) {
  auto bytes = readFileBytes(path, kMaxTableFileBytes);
  if (!bytes) return bytes.error();
  return parseCdt(std::string(bytes->begin(), bytes->end()), path);
}

Status saveCdt(const std::string& path, const CdtDocument& doc) {
  const std::string text = formatCdt(doc);
  return writeFileAtomically(path, Bytes(text.begin(), text.end()));
}

}  // namespace ctab
