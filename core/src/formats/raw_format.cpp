#include "ctab/formats/raw_format.h"

namespace ctab {

Result<TableDocument> decodeRaw(const Bytes& bytes, const std::string& path,
                                const ClassSet& classes) {
  if (bytes.empty()) return fileError(path, "file is empty");
  if (bytes.size() != static_cast<std::size_t>(kTableCells))
    return fileError(path, "is " + std::to_string(bytes.size()) +
                               " bytes; a raw table has exactly 262144 (one byte per cell)");
  TableDocument doc{classes, ColorTable(std::vector<ClassBits>(bytes.begin(), bytes.end())), {}};
  if (const ClassBits unknown = unknownBits(doc))
    return fileError(path, "cells use class bits " + doc.classes.describe(unknown) + " but only " +
                               std::to_string(classes.size()) +
                               " classes are named (give them all with --classes)");
  return doc;
}

Bytes encodeRaw(const ColorTable& table) {
  return Bytes(table.data(), table.data() + kTableCells);
}

}  // namespace ctab
