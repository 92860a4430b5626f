// Edits of a table's class set: rename, recolour, add, remove, reorder. Each edit is
// a ClassMapping, the new set plus the old bit each new class takes its cells from,
// so that one function carries the cells (and a CDT's rectangles) of any edit over.
#pragma once

#include <string>
#include <vector>

#include "ctab/class_set.h"
#include "ctab/color_detection_table.h"
#include "ctab/color_table.h"

namespace ctab {

struct ClassMapping {
  ClassSet classes;         ///< the set after the edit
  std::vector<int> source;  ///< source[i]: the old bit of new class i; -1: a new, empty class
};

/// @brief The name must be valid (see invalidClassName) and not another class's.
Result<ClassMapping> renameClass(const ClassSet& classes, int bit, const std::string& name);
Result<ClassMapping> recolourClass(const ClassSet& classes, int bit, Rgb colour);
/// @brief Appends an empty class; fails when the set holds eight already.
Result<ClassMapping> addClass(const ClassSet& classes, BaseClass added);
/// @brief Drops the class: its bit is cleared in every cell (an ambiguous set loses
/// that member) and the classes above it move down one bit.
Result<ClassMapping> removeClass(const ClassSet& classes, int bit);
/// @brief order[i] is the old bit of new class i: a permutation of the set's bits.
Result<ClassMapping> reorderClasses(const ClassSet& classes, const std::vector<int>& order);

/// @brief The mapping that undoes `forward` (whose classes before were `before`):
/// a removed class comes back empty, moved classes move back.
ClassMapping inverseMapping(const ClassMapping& forward, const ClassSet& before);

/// @brief A cell's classes after the mapping. Bits that name no class of the old set
/// are dropped (documents hold none: every reader refuses them).
ClassBits remapBits(ClassBits bits, const ClassMapping& mapping);

/// @brief The cell changes that carry a table over to the mapping's classes.
ChangeList remapChanges(const ColorTable& table, const ClassMapping& mapping);

/// @brief A CDT's rectangles carried over: each new class gets its source's.
ColorDetectionTable remapCdt(const ColorDetectionTable& cdt, const ClassMapping& mapping);

}  // namespace ctab
