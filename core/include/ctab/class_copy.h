// Copying classes between tables (the SSL-Vision users' request: one colour from
// one camera's table into another's). Classes are matched by name, so the two
// tables may order their classes differently.
#pragma once

#include <string>
#include <vector>

#include "ctab/formats/foreign_table.h"
#include "ctab/table_document.h"

namespace ctab {

enum class ClassCopyMode {
  Replace,  ///< the class's cells become exactly the source's cells of it
  Add,      ///< the source's cells of the class are added; the others keep it
};

/// @brief The changes that copy the named classes of `source` into `target` (which
/// is not modified). Every name must be a class of both tables; the error names the
/// first that is not. Other classes of a cell are kept (a cell may become ambiguous).
Result<ChangeList> copyClasses(const TableDocument& target, const TableDocument& source,
                               const std::vector<std::string>& names, ClassCopyMode mode);

/// @brief The cells of `source` under the classes of `target` (an import into a set,
/// whose tables share their classes): each source class becomes the target class the
/// mapping's pairs (source name, target name) give, else the target class of the same
/// name; the classes the mapping drops are left out (their bit cleared, an ambiguous
/// set keeps its other members). Several source classes may become one. Fails, naming
/// them all, on source classes with no counterpart, and on pairs that name no class.
Result<ColorTable> translateClasses(const TableDocument& source, const ClassSet& target,
                                    const ForeignClassMap& mapping);

/// @brief The names of the source's classes with no class of the same name in
/// `target`, in the source's order.
std::vector<std::string> classesWithoutCounterpart(const ClassSet& source, const ClassSet& target);

/// @brief The names of the classes two tables share, in the source's order.
std::vector<std::string> sharedClassNames(const ClassSet& target, const ClassSet& source);

}  // namespace ctab
