#include "ctab/class_copy.h"

#include <algorithm>
#include <array>

namespace ctab {
namespace {

int bitOf(const ClassSet& set, const std::string& name) {
  for (int i = 0; i < set.size(); ++i)
    if (set.at(i).name == name) return i;
  return -1;
}

}  // namespace

std::vector<std::string> classesWithoutCounterpart(const ClassSet& source,
                                                   const ClassSet& target) {
  std::vector<std::string> missing;
  for (int i = 0; i < source.size(); ++i)
    if (bitOf(target, source.at(i).name) < 0) missing.push_back(source.at(i).name);
  return missing;
}

Result<ColorTable> translateClasses(const TableDocument& source, const ClassSet& target,
                                    const ForeignClassMap& mapping) {
  // Per source bit, the target bits it becomes (0: left out).
  std::array<ClassBits, kMaxClasses> into{};
  std::string missing;
  for (const auto& [from, to] : mapping.pairs) {
    if (bitOf(source.classes, from) < 0)
      return Error{"the class map names '" + from + "', which the table does not have"};
    if (bitOf(target, to) < 0)
      return Error{"the class map maps '" + from + "' onto '" + to + "', which is not a class here"};
  }
  for (int s = 0; s < source.classes.size(); ++s) {
    const std::string& name = source.classes.at(s).name;
    if (std::find(mapping.drop.begin(), mapping.drop.end(), name) != mapping.drop.end()) continue;
    int t = -1;
    for (const auto& [from, to] : mapping.pairs)
      if (from == name) t = bitOf(target, to);
    if (t < 0) t = bitOf(target, name);
    if (t < 0) {
      missing += (missing.empty() ? "" : ", ") + name;
      continue;
    }
    into[std::size_t(s)] = ClassBits(1u << t);
  }
  if (!missing.empty()) {
    std::string names;
    for (const BaseClass& c : target.all()) names += (names.empty() ? "" : ", ") + c.name;
    return Error{"no class " + missing + " here: map it onto one of " + names + ", or leave it out"};
  }
  ColorTable table;
  std::vector<std::uint32_t> cells;
  for (std::uint32_t i = 0; i < std::uint32_t(kTableCells); ++i) {
    const ClassBits from = source.table.cell(i);
    if (!from) continue;
    ClassBits to = 0;
    for (int s = 0; s < kMaxClasses; ++s)
      if (from & (1u << s)) to |= into[std::size_t(s)];
    if (to) (void)table.setCell(i, to);
  }
  return table;
}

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
