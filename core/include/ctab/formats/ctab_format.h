// The .ctab file format of Colortable Studio; its layout is documented in
// docs/ctab-format.md.
#pragma once

#include <string>

#include "ctab/file_io.h"
#include "ctab/table_document.h"

namespace ctab {

constexpr std::uint16_t kCtabMajorVersion = 1;  ///< readers reject a newer major version
constexpr std::uint16_t kCtabMinorVersion = 0;  ///< newer minors only add sections

/// @brief The bytes of a .ctab file (zlib-compressed cells, CRC-32 at the end).
Bytes encodeCtab(const TableDocument& doc);

/// @brief Parses a .ctab file; path only names the file in error messages.
Result<TableDocument> decodeCtab(const Bytes& bytes, const std::string& path);

}  // namespace ctab
