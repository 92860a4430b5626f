// Loading and saving tables in every supported format, chosen by file extension.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "ctab/formats/cdt_format.h"
#include "ctab/formats/foreign_formats.h"
#include "ctab/table_document.h"

namespace ctab {

/// Foreign: another team's format (ctab/formats/foreign_formats.h).
enum class TableFormat { Ctab, C64, Raw, Cdt, Foreign };

/// @brief The format of a path's extension (.ctab, .c64, .raw, .cdt, and the foreign
/// formats' own: .xml, .lut, .yaml, .nnmc, .col, .mtb; any case).
std::optional<TableFormat> formatFromPath(const std::string& path);
const char* formatName(TableFormat format);

/// @brief A file's format exactly: ours, or which foreign one.
struct FileFormat {
  TableFormat kind = TableFormat::Ctab;
  const ForeignFormat* foreign = nullptr;
  /// @brief As --format names it ("ctab", "bhuman", "raw", "cdt", "nubots-lut", ...).
  std::string name() const;
  std::string title() const;
};

/// @brief The classes a format's files name, with the values that stand for them
/// (other teams' formats and B-Human's .c64, whose classes are a fixed enum), or
/// null for formats that store our own class set or none (.ctab, .cdt, .raw).
const ForeignSpec* foreignSpecOf(const FileFormat& format);

/// @brief Every --format name, for help texts.
std::vector<std::string> formatNames();

/// @brief The format to read or write `path` in: `forced` (a --format name) when given,
/// else by extension (.c64: B-Human's). On loading, a .c64 of exactly 262,144 bytes
/// that does not read as B-Human's runs is NaoTH's.
Result<FileFormat> resolveFormat(const std::string& path, const std::string& forced);

struct LoadOptions {
  /// Class names for formats that carry none (.raw) or to replace B-Human's (.c64).
  std::optional<ClassSet> classes;
  /// A --format name where the extension or size is ambiguous.
  std::string format;
  /// Foreign formats: the class mapping and the 128^3 merge policy.
  ImportOptions import;
  /// When given, receives the policies' counts and the warnings.
  ConversionReport* report = nullptr;
  /// When given, receives the format the file was read as.
  FileFormat* formatRead = nullptr;
  /// A .ctab holding several tables: the one to read (default: its first).
  std::string table;
};

Result<TableDocument> loadTable(const std::string& path, const LoadOptions& options = {});

/// @brief What a save could not keep (class names in .c64, cells in .cdt, ...):
/// one line per loss, for the user to see.
using SaveWarnings = std::vector<std::string>;

struct SaveOptions {
  /// A --format name where the extension is ambiguous (.raw, .c64).
  std::string format;
  /// Foreign formats: the class mapping and the lossy steps' policies.
  ExportOptions exportOptions;
  /// When given, receives the policies' counts.
  ConversionReport* report = nullptr;
};

/// @brief A table as the bytes of a file, and what that format could not keep.
struct EncodedTable {
  Bytes bytes;
  SaveWarnings warnings;
};

/// @brief The file saveTable() would write, without writing it: for showing the
/// report before the user accepts.
Result<EncodedTable> encodeTable(const std::string& path, const TableDocument& doc,
                                 const SaveOptions& options = {});

/// @brief Saves atomically; an existing file is replaced only by a complete new one.
Result<SaveWarnings> saveTable(const std::string& path, const TableDocument& doc,
                               const SaveOptions& options = {});

/// @brief Every table of a file: a .ctab's set, or any other format's one table
/// (named after nothing: a set of one).
Result<TableSet> loadTableSet(const std::string& path, const LoadOptions& options = {});

/// @brief The index of table `name` among a file's tables (`names` in their order; a
/// file of one unnamed table has one empty name). The one wording of "no such table"
/// for the CLI's and the editor's FILE:NAME: the error names the file and its tables,
/// or says that the file holds just one table.
Result<std::size_t> tableIndex(const std::vector<std::string>& names, const std::string& name,
                               const std::string& path);

/// @brief Table `name` of a set read from `path`, as a document ("": the first). The
/// error is tableIndex's.
Result<TableDocument> tableNamed(const TableSet& set, const std::string& name,
                                 const std::string& path);

/// @brief Saves a set of tables as a .ctab, atomically. Fails for other formats when
/// the set holds more than one table (export one with saveTable()).
Result<SaveWarnings> saveTableSet(const std::string& path, const TableSet& set,
                                  const SaveOptions& options = {});

/// @brief "FILE:NAME" as ctab segment --table takes it: the file and the table name
/// (empty when none). A path that exists as given is taken whole, colons and all.
std::pair<std::string, std::string> splitTableSpec(const std::string& spec);

/// @brief A .cdt file as its rectangles (loadTable() gives their rasterization).
Result<CdtDocument> loadCdt(const std::string& path);

/// @brief Saves the rectangles themselves, atomically: nothing is lost.
Status saveCdt(const std::string& path, const CdtDocument& doc);

}  // namespace ctab
