// What a table file holds: the class set, the cells and free-form metadata.
#pragma once

#include <map>
#include <string>

#include "ctab/class_set.h"
#include "ctab/color_table.h"

namespace ctab {

/// @brief Free metadata, key -> text. Keys in common use: venue, lighting, camera,
/// author, notes, created (ISO 8601 UTC, set on first save).
using Metadata = std::map<std::string, std::string>;

struct TableDocument {
  ClassSet classes = ClassSet::defaults();
  ColorTable table;
  Metadata metadata;
};

/// @brief Sets metadata "created" to the current UTC time (ISO 8601) unless present.
void stampCreatedIfMissing(Metadata& metadata);

/// @brief Bits used by some cell that name no class of the set (0 when consistent).
ClassBits unknownBits(const TableDocument& doc);

}  // namespace ctab
