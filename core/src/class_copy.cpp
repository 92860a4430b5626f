#include "ctab/class_copy.h"

namespace ctab {
namespace {

int bitOf(const ClassSet& set, const std::string& name) {
  for (int i = 0; i < set.size(); ++i)
    if (set.at(i).name == name) return i;
  return -1;
}

}  // namespace

std::vector<std::string> sharedClassNames(const ClassSet& target, const ClassSet& source) {
  std::vector<std::string> names;
  for (int i = 0; i < source.size(); ++i)
    if (bitOf(target, source.at(i).name) >= 0) names.push_back(source.at(i).name);
  return names;
}

Result<ChangeList> copyClasses(const TableDocument& target, const TableDocument& source,
                               const std::vector<std::string>& names, ClassCopyMode mode) {
  // Per class, the target's bit and the source's.
  ClassBits copied = 0;
  std::vector<std::pair<int, int>> bits;
  for (const std::string& name : names) {
    const int t = bitOf(target.classes, name), s = bitOf(source.classes, name);
    if (t < 0) return Error{"the table has no class '" + name + "' to copy into"};
    if (s < 0) return Error{"the source table has no class '" + name + "'"};
    bits.emplace_back(t, s);
    copied |= ClassBits(1u << t);
  }
  ChangeList changes;
  for (std::uint32_t i = 0; i < std::uint32_t(kTableCells); ++i) {
    const ClassBits before = target.table.cell(i), from = source.table.cell(i);
    ClassBits after = mode == ClassCopyMode::Replace ? ClassBits(before & ~copied) : before;
    for (const auto& [t, s] : bits)
      if (from & (1u << s)) after |= ClassBits(1u << t);
    if (after != before) changes.push_back({i, before, after});
  }
  return changes;
}

}  // namespace ctab
