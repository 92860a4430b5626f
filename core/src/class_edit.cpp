#include "ctab/class_edit.h"

#include <algorithm>
#include <array>

namespace ctab {
namespace {

Status checkBit(const ClassSet& classes, int bit) {
  if (bit < 0 || bit >= classes.size())
    return Error{"no class at bit " + std::to_string(bit) + " (the table has " +
                 std::to_string(classes.size()) + ")"};
  return {};
}

// Builds the set class by class, so that ClassSet::add checks every name again.
Result<ClassSet> buildSet(const std::vector<BaseClass>& list) {
  ClassSet out;
  for (const BaseClass& c : list)
    if (Status added = out.add(c); !added) return added.error();
  return out;
}

std::vector<int> identity(int n) {
  std::vector<int> order(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
    order[static_cast<std::size_t>(i)] = i;
  return order;
}

// One class changed in place: the cells stay where they are.
template <typename Change>
Result<ClassMapping> changeOneClass(const ClassSet& classes, int bit, Change&& change) {
  if (Status ok = checkBit(classes, bit); !ok) return ok.error();
  std::vector<BaseClass> list = classes.all();
  change(list[static_cast<std::size_t>(bit)]);
  auto set = buildSet(list);
  if (!set) return set.error();
  return ClassMapping{std::move(set.value()), identity(classes.size())};
}
}  // namespace

Result<ClassMapping> renameClass(const ClassSet& classes, int bit, const std::string& name) {
  return changeOneClass(classes, bit, [&](BaseClass& c) { c.name = name; });
}

Result<ClassMapping> recolourClass(const ClassSet& classes, int bit, Rgb colour) {
  return changeOneClass(classes, bit, [&](BaseClass& c) { c.color = colour; });
}

Result<ClassMapping> addClass(const ClassSet& classes, BaseClass added) {
  ClassSet set = classes;
  if (Status ok = set.add(std::move(added)); !ok) return ok.error();
  std::vector<int> source = identity(classes.size());
  source.push_back(-1);
  return ClassMapping{std::move(set), std::move(source)};
}

Result<ClassMapping> removeClass(const ClassSet& classes, int bit) {
  if (Status ok = checkBit(classes, bit); !ok) return ok.error();
  std::vector<BaseClass> list;
  std::vector<int> source;
  for (int i = 0; i < classes.size(); ++i) {
    if (i == bit) continue;
    list.push_back(classes.at(i));
    source.push_back(i);
  }
  auto set = buildSet(list);
  if (!set) return set.error();
  return ClassMapping{std::move(set.value()), std::move(source)};
}

Result<ClassMapping> reorderClasses(const ClassSet& classes, const std::vector<int>& order) {
  std::vector<int> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  if (sorted != identity(classes.size()))
    return Error{"a new class order must name each of the " + std::to_string(classes.size()) +
                 " classes once"};
  std::vector<BaseClass> list;
  for (int old : order)
    list.push_back(classes.at(old));
  auto set = buildSet(list);
  if (!set) return set.error();
  return ClassMapping{std::move(set.value()), order};
}

ClassMapping inverseMapping(const ClassMapping& forward, const ClassSet& before) {
  ClassMapping back{before, std::vector<int>(static_cast<std::size_t>(before.size()), -1)};
  for (std::size_t i = 0; i < forward.source.size(); ++i)
    if (forward.source[i] >= 0) back.source[static_cast<std::size_t>(forward.source[i])] = int(i);
  return back;
}

ClassBits remapBits(ClassBits bits, const ClassMapping& mapping) {
  ClassBits out = 0;
  for (std::size_t i = 0; i < mapping.source.size(); ++i) {
    const int from = mapping.source[i];
    if (from >= 0 && (bits >> from) & 1u) out |= static_cast<ClassBits>(1u << i);
  }
  return out;
}

ChangeList remapChanges(const ColorTable& table, const ClassMapping& mapping) {
  // Every edit maps whole bytes, so one look-up per cell does it.
  std::array<ClassBits, 256> lut{};
  for (int v = 0; v < 256; ++v)
    lut[static_cast<std::size_t>(v)] = remapBits(static_cast<ClassBits>(v), mapping);
  ChangeList changes;
  const ClassBits* cells = table.data();
  for (std::uint32_t i = 0; i < static_cast<std::uint32_t>(kTableCells); ++i) {
    const ClassBits after = lut[cells[i]];
    if (after != cells[i]) changes.push_back(CellChange{i, cells[i], after});
  }
  return changes;
}

ColorDetectionTable remapCdt(const ColorDetectionTable& cdt, const ClassMapping& mapping) {
  ColorDetectionTable out(mapping.classes);
  for (std::size_t i = 0; i < mapping.source.size(); ++i) {
    const int from = mapping.source[i];
    if (from < 0) continue;
    for (int level = 0; level < kCdtLevels; ++level)
      out.setRect(static_cast<int>(i), level, cdt.rect(from, level));
  }
  return out;
}

}  // namespace ctab
