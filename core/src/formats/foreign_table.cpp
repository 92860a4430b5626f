#include "ctab/formats/foreign_table.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <sstream>

namespace ctab {
namespace {

std::string normalized(const std::string& name) {
  std::string out;
  for (unsigned char c : name)
    if (c != ' ' && c != '_' && c != '-') out += static_cast<char>(std::tolower(c));
  return out;
}

std::string trimmed(const std::string& s) {
  const auto begin = s.find_first_not_of(" \t\r");
  if (begin == std::string::npos) return "";
  return s.substr(begin, s.find_last_not_of(" \t\r") - begin + 1);
}

bool listed(const std::vector<std::string>& names, const std::string& name) {
  return std::any_of(names.begin(), names.end(),
                     [&](const std::string& n) { return sameClassName(n, name); });
}

// Whether a format's class is meant by `theirs`: its own name or its first of ours.
bool namesForeignClass(const ForeignClass& c, const std::string& theirs) {
  return sameClassName(c.name, theirs) || sameClassName(c.ours.front(), theirs);
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names)
    out += (out.empty() ? "" : ", ") + n;
  return out;
}

// A cell value decoded to the set of the format's classes (bit i: class i).
using ForeignMask = std::uint32_t;

// Per byte value: its classes, or nullopt when the format gives the value no meaning.
std::array<std::optional<ForeignMask>, 256> valueMasks(const ForeignSpec& spec) {
  std::array<std::optional<ForeignMask>, 256> masks{};
  if (spec.bitmask) {
    std::uint32_t known = spec.ignoredBits;
    for (std::uint8_t b : spec.bits)
      known |= b;
    for (int v = 0; v < 256; ++v) {
      if (v & ~known) continue;
      ForeignMask m = 0;
      for (std::size_t i = 0; i < spec.bits.size(); ++i)
        if (v & spec.bits[i]) m |= 1u << i;
      masks[static_cast<std::size_t>(v)] = m;
    }
    return masks;
  }
  masks[spec.empty] = 0;
  for (const ForeignValue& fv : spec.values) {
    ForeignMask m = 0;
    for (int c : fv.classes)
      m |= 1u << c;
    masks[fv.value] = m;
  }
  return masks;
}

// The grid cells that one axis coordinate of ours covers (finer grids) or lies in.
struct AxisSpan {
  int first, count;
};
AxisSpan spanOf(int ours, int bits) {
  if (bits >= kTableBitsPerChannel)
    return {ours << (bits - kTableBitsPerChannel), 1 << (bits - kTableBitsPerChannel)};
  return {ours >> (kTableBitsPerChannel - bits), 1};
}

// The most frequent of n values; ties go to the first of them. `skipEmpty` counts
// only values other than `empty` (unless all are empty).
template <typename T>
T mostFrequent(const T* v, int n, bool skipEmpty, T empty) {
  T best = v[0];
  int bestCount = 0;
  for (int i = 0; i < n; ++i) {
    if (skipEmpty && v[i] == empty) continue;
    int count = 0;
    for (int j = 0; j < n; ++j)
      count += v[j] == v[i];
    if (count > bestCount) {
      best = v[i];
      bestCount = count;
    }
  }
  return bestCount == 0 ? empty : best;
}

// A format's class as its users know it: the name, and the value that stands for it in
// one-value-per-cell formats ("blue (6)"), since the same name means other colours in
// other teams' enums.
std::string foreignClassLabel(const ForeignSpec& spec, int index) {
  std::string label = spec.classes[std::size_t(index)].name;
  if (!spec.bitmask)
    for (const ForeignValue& fv : spec.values)
      if (fv.classes.size() == 1 && fv.classes[0] == index)
        label += " (" + std::to_string(fv.value) + ")";
  return label;
}

}  // namespace

bool sameClassName(const std::string& a, const std::string& b) {
  return normalized(a) == normalized(b);
}

std::uint32_t ForeignSpec::index(int y, int cb, int cr) const {
  if (order == ForeignAxisOrder::YSlowest)
    return static_cast<std::uint32_t>((y << (bitsCb + bitsCr)) | (cb << bitsCr) | cr);
  return static_cast<std::uint32_t>((cr << (bitsCb + bitsY)) | (cb << bitsY) | y);
}

Result<ForeignClassMap> loadClassMap(const std::string& path) {
  auto text = readFileBytes(path, kMaxTextFileBytes);
  if (!text) return text.error();
  return parseClassMap(std::string(text->begin(), text->end()), path);
}

Result<ForeignClassMap> parseClassMap(const std::string& text, const std::string& path) {
  ForeignClassMap mapping;
  std::istringstream in(text);
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    const std::string content = trimmed(line.substr(0, line.find('#')));
    if (content.empty()) continue;
    const auto eq = content.find('=');
    if (eq == std::string::npos)
      return fileError(path, "line " + std::to_string(number) +
                                 ": expected 'theirs = ours', got '" + content + "'");
    const std::string theirs = trimmed(content.substr(0, eq));
    const std::string ours = trimmed(content.substr(eq + 1));
    if (theirs.empty() || ours.empty())
      return fileError(path, "line " + std::to_string(number) + ": a class name is missing");
    if (auto bad = invalidClassName(ours))
      return fileError(path, "line " + std::to_string(number) + ": " + *bad);
    mapping.pairs.emplace_back(theirs, ours);
  }
  return mapping;
}

void ConversionReport::count(const std::string& policy, std::size_t cells, std::size_t ties) {
  if (cells == 0) return;
  for (Decided& d : decided)
    if (d.policy == policy) {
      d.cells += cells;
      d.ties += ties;
      return;
    }
  decided.push_back({policy, cells, ties});
}

std::string ConversionReport::policyLine() const {
  std::string line;
  for (const Decided& d : decided)
    line += (line.empty() ? "" : ", ") + d.policy + " decided " + std::to_string(d.cells) +
            (d.cells == 1 ? " cell" : " cells") +
            (d.ties ? " (" + std::to_string(d.ties) + (d.ties == 1 ? " tie)" : " ties)") : "");
  return line;
}

Result<TableDocument> importForeign(const ForeignSpec& formatSpec, const ForeignGrid& grid,
                                    const ImportOptions& options, const std::string& path,
                                    ConversionReport& report) {
  ForeignSpec spec = formatSpec;
  report.warnings.insert(report.warnings.end(), grid.warnings.begin(), grid.warnings.end());
  if (grid.bitsY) spec.bitsY = grid.bitsY;
  if (grid.bitsCb) spec.bitsCb = grid.bitsCb;
  if (grid.bitsCr) spec.bitsCr = grid.bitsCr;
  if (grid.cells.size() != static_cast<std::size_t>(spec.cellCount()))
    return fileError(path, "holds " + std::to_string(grid.cells.size()) + " cells; " + spec.title +
                               " has " + std::to_string(spec.cellCount()));
  const auto masks = valueMasks(spec);
  ForeignMask occurring = 0;
  for (std::size_t i = 0; i < grid.cells.size(); ++i) {
    const auto m = masks[grid.cells[i]];
    if (!m)
      return fileError(path, "cell " + std::to_string(i) + " holds " +
                                 std::to_string(grid.cells[i]) + ", which " + spec.title +
                                 " does not define");
    occurring |= *m;
  }
  for (const auto& pair : options.mapping.pairs) {
    const std::string& theirs = pair.first;  // (a structured binding: no lambda capture in C++17)
    if (std::none_of(spec.classes.begin(), spec.classes.end(),
                     [&](const ForeignClass& c) { return namesForeignClass(c, theirs); }))
      return Error{"class map: " + spec.title + " has no class '" + theirs + "'"};
  }
  // Our name for each of the format's classes that occurs and is kept.
  std::vector<std::string> names;  // our classes, in the format's order
  std::vector<int> bitOf(spec.classes.size(), -1);
  for (std::size_t i = 0; i < spec.classes.size(); ++i) {
    const ForeignClass& c = spec.classes[i];
    if (!(occurring & (1u << i))) continue;
    if (std::any_of(options.mapping.drop.begin(), options.mapping.drop.end(),
                    [&](const std::string& d) { return namesForeignClass(c, d); }))
      continue;
    std::string name = c.ours.front();
    for (const auto& [theirs, ours] : options.mapping.pairs)
      if (namesForeignClass(c, theirs)) name = ours;
    auto it = std::find_if(names.begin(), names.end(),
                           [&](const std::string& n) { return sameClassName(n, name); });
    if (it == names.end()) it = names.insert(names.end(), name);
    bitOf[i] = static_cast<int>(it - names.begin());
  }
  if (names.size() > static_cast<std::size_t>(kMaxClasses))
    return fileError(path, std::to_string(names.size()) + " classes occur (" + joined(names) +
                               "), at most " + std::to_string(kMaxClasses) +
                               " fit: map some together with --class-map or leave some out "
                               "with --drop");
  auto classes = ClassSet::fromNames(names);
  if (!classes) return fileError(path, classes.error().message);
  for (std::size_t i = 0; i < spec.classes.size(); ++i)
    if (occurring & (1u << i))
      report.mappings.push_back(spec.title + "'s " + spec.classes[i].name +
                                (bitOf[i] >= 0 ? " -> " + names[std::size_t(bitOf[i])]
                                               : std::string(" left out")));
  auto ourBits = [&](ForeignMask m) {
    ClassBits bits = 0;
    for (; m != 0; m &= m - 1) {
      const int b = bitOf[static_cast<std::size_t>(__builtin_ctz(m))];
      if (b >= 0) bits = static_cast<ClassBits>(bits | (1u << b));
    }
    return bits;
  };
  std::array<ClassBits, 256> bitsOfValue{};
  for (int v = 0; v < 256; ++v)
    if (masks[static_cast<std::size_t>(v)])
      bitsOfValue[static_cast<std::size_t>(v)] = ourBits(*masks[static_cast<std::size_t>(v)]);

  std::vector<ClassBits> cells(kTableCells);
  std::size_t disagreed = 0;
  std::vector<ClassBits> sub;
  for (int y = 0; y < kTableSide; ++y) {
    const AxisSpan sy = spanOf(y, spec.bitsY);
    for (int cb = 0; cb < kTableSide; ++cb) {
      const AxisSpan scb = spanOf(cb, spec.bitsCb);
      for (int cr = 0; cr < kTableSide; ++cr) {
        const AxisSpan scr = spanOf(cr, spec.bitsCr);
        sub.clear();
        for (int i = 0; i < sy.count; ++i)
          for (int j = 0; j < scb.count; ++j)
            for (int k = 0; k < scr.count; ++k)
              sub.push_back(
                  bitsOfValue[grid.cells[spec.index(sy.first + i, scb.first + j, scr.first + k)]]);
        ClassBits cell = sub[0];
        const bool agree =
            std::all_of(sub.begin(), sub.end(), [&](ClassBits b) { return b == cell; });
        if (!agree) {
          ++disagreed;
          if (options.merge == MergePolicy::Union)
            for (ClassBits b : sub)
              cell = static_cast<ClassBits>(cell | b);
          else
            cell = mostFrequent(sub.data(), static_cast<int>(sub.size()), false, ClassBits{0});
        }
        cells[cellIndex(CellCoord{y, cb, cr})] = cell;
      }
    }
  }
  report.count(options.merge == MergePolicy::Union ? "--merge union" : "--merge majority",
               disagreed);
  TableDocument doc{std::move(classes.value()), ColorTable(std::move(cells)), {}};
  doc.metadata["imported-from"] = spec.title;
  return doc;
}

Result<std::vector<int>> priorityRanks(const ClassSet& classes,
                                       const std::vector<std::string>& priority) {
  std::vector<int> rank(static_cast<std::size_t>(kMaxClasses), kMaxClasses);
  int next = 0;
  for (const std::string& name : priority) {
    const auto bit = classes.indexOf(name);
    if (!bit) return Error{"--priority: the table has no class '" + name + "'"};
    if (rank[static_cast<std::size_t>(*bit)] == kMaxClasses)
      rank[static_cast<std::size_t>(*bit)] = next++;
  }
  for (int b = 0; b < kMaxClasses; ++b)
    if (rank[static_cast<std::size_t>(b)] == kMaxClasses)
      rank[static_cast<std::size_t>(b)] = next++;
  return rank;
}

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
                               spec.title + taken + ": map with --class-map (theirs = " +
                               unmapped.front() + ") or leave out with --drop " + unmapped.front());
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
    if (into.size() > 1)
      report.warnings.push_back(path + ": " + joined(into) + " all become " + spec.title + "'s " +
                                spec.classes[i].name);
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
        } else if (!options.priority.empty()) {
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
        if (options.ambiguous == AmbiguousPolicy::Priority)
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
  report.count(options.ambiguous == AmbiguousPolicy::Priority ? "--priority" : "--ambiguous none",
               resolved);
  if (kept > 0)
    report.warnings.push_back(path + ": " + std::to_string(kept) +
                              (kept == 1 ? " cell holds an ambiguous set" : " cells hold ambiguous sets") +
                              ", which " + spec.singleClassReader +
                              " gives no meaning: resolve them with --priority or --ambiguous none");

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
            case YMergePolicy::Majority: {
              // The most frequent value. A tie never loses a class to empty levels: a
              // class beats the empty value, and of tied classes the one first in the
              // priority list wins (issue 20: ties went to the lowest level, empty or not).
              int bestCount = 0;
              bool tie = false;
              for (int a = 0; a < n; ++a) {
                int count = 0;
                for (int b = 0; b < n; ++b) count += values[std::size_t(b)] == values[std::size_t(a)];
                const std::uint8_t v = values[std::size_t(a)];
                if (count > bestCount) {
                  value = v, bestCount = count, tie = false;
                } else if (count == bestCount && v != value) {
                  tie = true;
                  const bool better = value == empty || (v != empty && valueRank[v] < valueRank[value]);
                  if (better) value = v;
                }
              }
              ties += tie;
              break;
            }
            case YMergePolicy::Any:
              value = mostFrequent(values.data(), n, true, empty);
              break;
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
