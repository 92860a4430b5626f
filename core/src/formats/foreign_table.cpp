// The other teams' tables into ours (importForeign) and the class maps and reports
// of a conversion; the way back is foreign_export.cpp.
#include "ctab/formats/foreign_table.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <sstream>

#include "formats/foreign_naming.h"

namespace ctab {

using namespace foreign_detail;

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

bool formatNamesClass(const ForeignSpec& spec, const std::string& name) {
  return std::any_of(spec.classes.begin(), spec.classes.end(),
                     [&](const ForeignClass& c) { return namesForeignClass(c, name); });
}

}  // namespace ctab
