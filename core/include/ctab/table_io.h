// Loading and saving tables in every supported format, chosen by file extension.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "ctab/formats/cdt_format.h"
#include "ctab/table_document.h"

namespace ctab {

enum class TableFormat { Ctab, C64, Raw, Cdt };

/// @brief The format of a path's extension (.ctab, .c64, .raw, .cdt; any case).
std::optional<TableFormat> formatFromPath(const std::string& path);
const char* formatName(TableFormat format);

struct LoadOptions {
  /// Class names for formats that carry none (.raw) or to replace B-Human's (.c64).
  std::optional<ClassSet> classes;
};

Result<TableDocument> loadTable(const std::string& path, const LoadOptions& options = {});

/// @brief What a save could not keep (class names in .c64, cells in .cdt, ...):
/// one line per loss, for the user to see.
using SaveWarnings = std::vector<std::string>;

/// @brief Saves atomically; an existing file is replaced only by a complete new one.
Result<SaveWarnings> saveTable(const std::string& path, const TableDocument& doc);

/// @brief A .cdt file as its rectangles (loadTable() gives their rasterization).
Result<CdtDocument> loadCdt(const std::string& path);

/// @brief Saves the rectangles themselves, atomically: nothing is lost.
Status saveCdt(const std::string& path, const CdtDocument& doc);

}  // namespace ctab
