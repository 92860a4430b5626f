// The .ctab file format of Colortable Studio; its layout is documented in
// docs/ctab-format.md.
#pragma once

#include <string>

#include "ctab/file_io.h"
#include "ctab/table_document.h"

namespace ctab {

constexpr std::uint16_t kCtabMajorVersion = 1;  ///< readers reject a newer major version
/// Newer minors only add sections. 1: named tables (TNAM, TABL), written only when a
/// file holds more than one table or names its table. 2: the calibrate mode's clicks
/// (SMPL), written only when a table has some.
constexpr std::uint16_t kCtabMinorVersion = 2;

/// @brief The bytes of a .ctab file (zlib-compressed cells, CRC-32 at the end).
Bytes encodeCtab(const TableDocument& doc);

/// @brief The bytes of a .ctab file holding a set of tables. Its first table is where
/// version 1.0 readers find a file's one table.
Bytes encodeCtabSet(const TableSet& set);

/// @brief Parses a .ctab file: its first table; path only names the file in errors.
Result<TableDocument> decodeCtab(const Bytes& bytes, const std::string& path);

/// @brief Parses a .ctab file with all its tables.
Result<TableSet> decodeCtabSet(const Bytes& bytes, const std::string& path);

}  // namespace ctab
