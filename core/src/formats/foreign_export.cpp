// Our tables into the other teams' grids (exportForeign): each grid cell gets the
// class the chosen policy gives it, and the report says what could not be kept.
#include <algorithm>
#include <array>

#include "ctab/formats/foreign_table.h"

#include "formats/foreign_naming.h"

namespace ctab {

using namespace foreign_detail;

Result<std::vector<int>> priorityRanks(const ClassSet& classes,
                                       const std::vector<std::string>& priority) {
  std::vector<int> rank(static_cast<std::size_t>(kMaxClasses), kMaxClasses);
  int next = 0;
  for (const std::string& name : priority) {
    const auto bit = classes.indexOf(name);
    if (!bit) {
      std::string names;
      for (const BaseClass& c : classes.all()) names += (names.empty() ? "" : ", ") + c.name;
      return Error{"--priority " + name + ": the table has no such class (its classes: " + names +
                   ")"};
    }
    if (rank[static_cast<std::size_t>(*bit)] == kMaxClasses)
      rank[static_cast<std::size_t>(*bit)] = next++;
  }
  for (int b = 0; b < kMaxClasses; ++b)
    if (rank[static_cast<std::size_t>(b)] == kMaxClasses)
      rank[static_cast<std::size_t>(b)] = next++;
  return rank;
}

namespace {
// "--drop a --drop b": the flags that leave the classes out, one per class.
std::string dropFlags(const std::vector<std::string>& names) {
  std::string flags;
  for (const std::string& name : names) flags += (flags.empty() ? "--drop " : " --drop ") + name;
  return flags;
}
}  // namespace

int foreignClassFor(const ForeignSpec& spec, const ForeignClassMap& mapping,
                    const std::string& ours) {
  if (listed(mapping.drop, ours)) return -2;
  // An explicit pair wins; a format class named in a pair is no longer matched by name.
  for (const auto& [theirs, mapped] : mapping.pairs)
    if (sameClassName(mapped, ours))
      for (std::size_t i = 0; i < spec.classes.size(); ++i)
        if (namesForeignClass(spec.classes[i], theirs)) return static_cast<int>(i);
  for (std::size_t i = 0; i < spec.classes.size(); ++i) {
    const ForeignClass& c = spec.classes[i];
    const bool taken = std::any_of(mapping.pairs.begin(), mapping.pairs.end(),
                                   [&](const auto& p) { return namesForeignClass(c, p.first); });
    if (!taken && (sameClassName(c.name, ours) || listed(c.ours, ours))) return static_cast<int>(i);
  }
  return -1;
}

Result<ForeignGrid> exportForeign(const ForeignSpec& spec, const TableDocument& doc,
                                  const ExportOptions& options, const std::string& path,
                                  ConversionReport& report) {
  ClassBits used = 0;
  for (int i = 0; i < kTableCells; ++i)
    used = static_cast<ClassBits>(used | doc.table.cell(static_cast<std::uint32_t>(i)));
  if (const ClassBits unknown = static_cast<ClassBits>(used & ~doc.classes.validBits()))
    return fileError(
        path, "cells use class bits " + doc.classes.describe(unknown) + " that name no class");
  // Each of our classes' counterpart.
  std::vector<int> target(static_cast<std::size_t>(kMaxClasses), -2);
  std::vector<std::string> unmapped;
  for (int b = 0; b < doc.classes.size(); ++b) {
    const std::string& name = doc.classes.at(b).name;
    target[static_cast<std::size_t>(b)] = foreignClassFor(spec, options.mapping, name);
    if (target[static_cast<std::size_t>(b)] == -1 && (used & (1u << b))) unmapped.push_back(name);
  }
  if (!unmapped.empty()) {
    // A class whose namesake the class map gave to another class of ours: say so, or
    // the map file's own line reads as the format lacking the class.
    std::string taken;
    for (const std::string& name : unmapped)
      for (const ForeignClass& c : spec.classes)
        if (sameClassName(c.name, name) || listed(c.ours, name))
          for (const auto& [theirs, ours] : options.mapping.pairs)
            if (namesForeignClass(c, theirs) && !sameClassName(ours, name)) {
              const std::string why = "; the class map's line '" + theirs + " = " + ours +
                                      "' gives " + spec.title + "'s " + c.name + " to " + ours;
              if (taken.find(why) == std::string::npos) taken += why;
            }
    return fileError(path, (unmapped.size() == 1 ? "class " : "classes ") + joined(unmapped) +
                               (unmapped.size() == 1 ? " has" : " have") + " no counterpart in " +
                               spec.title + taken + ": map " +
                               (unmapped.size() == 1 ? "it" : "each") +
                               " with --class-map (a line 'theirs = " + unmapped.front() +
                               "' per class) or leave " + (unmapped.size() == 1 ? "it" : "them") +
                               " out with " + dropFlags(unmapped));
  }
  for (int b = 0; b < doc.classes.size(); ++b) {
    if (!(used & (1u << b))) continue;
    const int t = target[static_cast<std::size_t>(b)];
    report.mappings.push_back(doc.classes.at(b).name +
                              (t >= 0 ? " -> " + spec.title + "'s " + foreignClassLabel(spec, t)
                                      : std::string(" left out")));
  }
  for (std::size_t i = 0; i < spec.classes.size(); ++i) {
    std::vector<std::string> into;
    for (int b = 0; b < doc.classes.size(); ++b)
      if (target[static_cast<std::size_t>(b)] == static_cast<int>(i) && (used & (1u << b)))
        into.push_back(doc.classes.at(b).name);
    if (into.size() > 1) report.merged.push_back(joined(into) + " -> " + spec.title + "'s " + spec.classes[i].name);
    if (into.size() > 1)
      report.warnings.push_back(path + ": " + joined(into) + (into.size() == 2 ? " both" : " all") +
                                " become " + spec.title + "'s " + spec.classes[i].name);
  }
  auto ranks = priorityRanks(doc.classes, options.priority);
  if (!ranks) return ranks.error();
  const std::vector<int>& rank = ranks.value();

  const std::uint8_t emptyValue = spec.bitmask ? 0 : spec.empty;
  // Our byte -> their value, and whether a policy had to decide it.
  std::array<std::uint8_t, 256> valueOf{};
  std::array<bool, 256> decided{}, keptSet{};
  std::array<int, 256> valueRank{};  // for --y-merge priority: best rank among a value's classes
  valueRank.fill(kMaxClasses);
  for (int v = 0; v < 256; ++v) {
    ForeignMask m = 0;
    int bestRank = kMaxClasses, bestClass = -1;
    for (int b = 0; b < kMaxClasses; ++b) {
      if (!(v & (1 << b)) || target[static_cast<std::size_t>(b)] < 0) continue;
      m |= 1u << target[static_cast<std::size_t>(b)];
      if (rank[static_cast<std::size_t>(b)] < bestRank) {
        bestRank = rank[static_cast<std::size_t>(b)];
        bestClass = target[static_cast<std::size_t>(b)];
      }
    }
    std::uint8_t value = spec.empty;
    if (spec.bitmask) {
      // A set the robot cannot read, resolved only when asked to (else kept, warned).
      if (spec.singleClassReader && __builtin_popcount(m) >= 2) {
        if (options.ambiguous == AmbiguousPolicy::None) {
          decided[static_cast<std::size_t>(v)] = true;
          m = 0;
        } else if (options.ambiguous == AmbiguousPolicy::Priority || !options.priority.empty()) {
          decided[static_cast<std::size_t>(v)] = true;
          m = 1u << bestClass;
        } else {
          keptSet[static_cast<std::size_t>(v)] = true;
        }
      }
      value = 0;
      for (std::size_t i = 0; i < spec.bits.size(); ++i)
        if (m & (1u << i)) value = static_cast<std::uint8_t>(value | spec.bits[i]);
    } else if (m != 0) {
      const auto exact =
          std::find_if(spec.values.begin(), spec.values.end(), [&](const ForeignValue& fv) {
            ForeignMask fm = 0;
            for (int c : fv.classes)
              fm |= 1u << c;
            return fm == m;
          });
      if (exact != spec.values.end()) {
        value = exact->value;
      } else {
        decided[static_cast<std::size_t>(v)] = true;
        if (options.ambiguous != AmbiguousPolicy::None)
          for (const ForeignValue& fv : spec.values)
            if (fv.classes.size() == 1 && fv.classes[0] == bestClass) value = fv.value;
      }
    }
    valueOf[static_cast<std::size_t>(v)] = value;
    if (value != emptyValue) valueRank[value] = std::min(valueRank[value], bestRank);
  }

  std::size_t resolved = 0, kept = 0;
  for (int i = 0; i < kTableCells; ++i) {
    resolved += decided[doc.table.cell(static_cast<std::uint32_t>(i))];
    kept += keptSet[doc.table.cell(static_cast<std::uint32_t>(i))];
  }
  report.count(options.ambiguous == AmbiguousPolicy::None ? "--ambiguous none" : "--priority",
               resolved);
  if (kept > 0)
    report.warnings.push_back(
        path + ": " + std::to_string(kept) +
        (kept == 1 ? " cell holds an ambiguous set" : " cells hold ambiguous sets") + ", which " +
        spec.singleClassReader +
        " gives no meaning: resolve them with --ambiguous priority (by the table's class "
        "order, or --priority's) or --ambiguous none");

  ForeignGrid grid;
  grid.cells.assign(static_cast<std::size_t>(spec.cellCount()), emptyValue);
  // Our cells covering one grid cell: one (finer or equal grids) or several (coarser).
  auto ourSpan = [](int g, int bits) {
    if (bits >= kTableBitsPerChannel) return AxisSpan{g >> (bits - kTableBitsPerChannel), 1};
    return AxisSpan{g << (kTableBitsPerChannel - bits), 1 << (kTableBitsPerChannel - bits)};
  };
  std::size_t merged = 0, ties = 0;
  std::vector<std::uint8_t> values;
  for (int gy = 0; gy < (1 << spec.bitsY); ++gy) {
    const AxisSpan sy = ourSpan(gy, spec.bitsY);
    for (int gcb = 0; gcb < (1 << spec.bitsCb); ++gcb) {
      const AxisSpan scb = ourSpan(gcb, spec.bitsCb);
      for (int gcr = 0; gcr < (1 << spec.bitsCr); ++gcr) {
        const AxisSpan scr = ourSpan(gcr, spec.bitsCr);
        values.clear();
        for (int i = 0; i < sy.count; ++i)
          for (int j = 0; j < scb.count; ++j)
            for (int k = 0; k < scr.count; ++k)
              values.push_back(
                  valueOf[doc.table.cell(CellCoord{sy.first + i, scb.first + j, scr.first + k})]);
        std::uint8_t value = values[0];
        if (!std::all_of(values.begin(), values.end(),
                         [&](std::uint8_t v) { return v == value; })) {
          ++merged;
          const std::uint8_t empty = emptyValue;
          const int n = static_cast<int>(values.size());
          switch (options.yMerge) {
            case YMergePolicy::Majority:
            case YMergePolicy::Any: {
              // The most frequent value (any: of the non-empty ones). A tie never loses
              // a class to empty levels: a class beats the empty value, and of tied
              // classes the one first in the priority list wins (issue 20: ties went to
              // the lowest level, empty or not; issue 30: so they still did under any).
              const bool skipEmpty = options.yMerge == YMergePolicy::Any;
              int bestCount = 0;
              bool tie = false;
              value = empty;
              for (int a = 0; a < n; ++a) {
                const std::uint8_t v = values[std::size_t(a)];
                if (skipEmpty && v == empty) continue;
                int count = 0;
                for (int b = 0; b < n; ++b) count += values[std::size_t(b)] == v;
                if (count > bestCount) {
                  value = v, bestCount = count, tie = false;
                } else if (count == bestCount && v != value) {
                  tie = true;
                  const bool better =
                      value == empty || (v != empty && valueRank[v] < valueRank[value]);
                  if (better) value = v;
                }
              }
              ties += tie;
              break;
            }
            case YMergePolicy::Priority:
              value = empty;
              for (std::uint8_t v : values)
                if (v != empty && (value == empty || valueRank[v] < valueRank[value])) value = v;
              break;
          }
        }
        grid.cells[spec.index(gy, gcb, gcr)] = value;
      }
    }
  }
  const char* yMergeNames[] = {"--y-merge majority", "--y-merge priority", "--y-merge any"};
  report.count(yMergeNames[static_cast<int>(options.yMerge)], merged, ties);
  return grid;
}

}  // namespace ctab
