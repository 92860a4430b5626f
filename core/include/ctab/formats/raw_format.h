// Raw tables: exactly 262,144 bytes, one class bitset per cell in index order
// ([Y>>2][Cb>>2][Cr>>2], Cr fastest). No class names: they come from --classes.
#pragma once

#include <string>

#include "ctab/file_io.h"
#include "ctab/table_document.h"

namespace ctab {

Result<TableDocument> decodeRaw(const Bytes& bytes, const std::string& path,
                                const ClassSet& classes);

Bytes encodeRaw(const ColorTable& table);

}  // namespace ctab
