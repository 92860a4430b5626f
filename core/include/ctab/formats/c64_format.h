// B-Human's .c64 colour tables (2009 code release): little-endian records
// `uint32 length, uint8 class` run-length encoding the 64^3 cells in index order,
// ended by a lone uint32 0. Value c (1..8) is bit c-1; 0x80|bits is an ambiguous set.
#pragma once

#include <string>

#include "ctab/file_io.h"
#include "ctab/table_document.h"

namespace ctab {

/// @brief Reads a .c64 table. Classes: B-Human's names (ClassSet::bhuman()) unless
/// classes is given; the cells' bits are the same either way.
Result<TableDocument> decodeC64(const Bytes& bytes, const std::string& path,
                                const ClassSet* classes = nullptr);

/// @brief Writes a table as .c64, bit i as value i+1. Fails when a cell holds an
/// ambiguous set with bit 7, which B-Human's encoding cannot express.
Result<Bytes> encodeC64(const ColorTable& table, const std::string& path);

}  // namespace ctab
