#include "ctab/table_io.h"

#include <algorithm>
#include <cctype>

#include "ctab/file_io.h"
#include "ctab/formats/c64_format.h"
#include "ctab/formats/cdt_format.h"
#include "ctab/formats/ctab_format.h"
#include "ctab/formats/raw_format.h"

namespace ctab {
namespace {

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

std::optional<TableFormat> formatFromPath(const std::string& path) {
  const std::string ext = lowerExtension(path);
  if (ext == "ctab") return TableFormat::Ctab;
  if (ext == "c64") return TableFormat::C64;
  if (ext == "raw") return TableFormat::Raw;
  if (ext == "cdt") return TableFormat::Cdt;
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
  }
  return "?";
}

namespace {

Result<TableDocument> decodeByFormat(TableFormat format, const std::string& path,
                                     const Bytes& bytes, const LoadOptions& options) {
  switch (format) {
    case TableFormat::Ctab:
      return decodeCtab(bytes, path);
    case TableFormat::C64:
      return decodeC64(bytes, path, options.classes ? &*options.classes : nullptr);
    case TableFormat::Raw:
      return decodeRaw(bytes, path, options.classes.value_or(ClassSet::defaults()));
    case TableFormat::Cdt: {
      auto parsed = parseCdt(std::string(bytes.begin(), bytes.end()), path);
      if (!parsed) return parsed.error();
      return TableDocument{parsed->cdt.classes(), parsed->cdt.rasterize(), parsed->metadata};
    }
  }
  return fileError(path, "unknown table format");
}

}  // namespace

Result<TableDocument> loadTable(const std::string& path, const LoadOptions& options) {
  const auto format = formatFromPath(path);
  if (!format) return fileError(path, "unknown table format (expected .ctab, .c64, .raw or .cdt)");
  auto bytes = readFileBytes(path);
  if (!bytes) return bytes.error();
  auto doc = decodeByFormat(*format, path, bytes.value(), options);
  if (!doc || !options.classes) return doc;
  // The given names replace the file's own; they must name every bit in use.
  doc->classes = *options.classes;
  if (const ClassBits unknown = unknownBits(doc.value()))
    return fileError(path, "cells use class bits " + doc->classes.describe(unknown) + " but only " +
                               std::to_string(doc->classes.size()) + " classes are named");
  return doc;
}

Result<SaveWarnings> saveTable(const std::string& path, const TableDocument& doc) {
  const auto format = formatFromPath(path);
  if (!format) return fileError(path, "unknown table format (expected .ctab, .c64, .raw or .cdt)");
  SaveWarnings warnings;
  Bytes bytes;
  switch (*format) {
    case TableFormat::Ctab:
      bytes = encodeCtab(doc);
      break;
    case TableFormat::C64: {
      auto encoded = encodeC64(doc.table, path);
      if (!encoded) return encoded.error();
      bytes = std::move(encoded.value());
      if (doc.classes != ClassSet::bhuman())
        warnings.push_back(path + ": .c64 keeps no class names: value c is bit c-1 (" +
                           doc.classes.describe(doc.classes.validBits()) + ")");
      if (!doc.metadata.empty()) warnings.push_back(path + ": .c64 keeps no metadata");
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
  Status written = writeFileAtomically(path, bytes);
  if (!written) return written.error();
  return warnings;
}

Result<CdtDocument> loadCdt(const std::string& path) {
  auto bytes = readFileBytes(path);
  if (!bytes) return bytes.error();
  return parseCdt(std::string(bytes->begin(), bytes->end()), path);
}

Status saveCdt(const std::string& path, const CdtDocument& doc) {
  const std::string text = formatCdt(doc);
  return writeFileAtomically(path, Bytes(text.begin(), text.end()));
}

}  // namespace ctab
