// Issue 20: every format converts a cell in one order, the drop and the class mapping
// first and then the ambiguity policy on what is left (the .c64 export resolved our
// sets first, so {skyblue, green} with --drop skyblue became empty, not green). Each
// format's grid against a per-cell reference on random tables, every policy.
#include <gtest/gtest.h>
#include <random>
#include <set>

#include "ctab/formats/c64_format.h"
#include "ctab/formats/foreign_formats.h"

#include "ctab/table_io.h"

#include "class_names.h"
#include "test_support.h"

namespace ctab::test {
namespace {

struct Reference {
  std::vector<std::uint32_t> masks;  // per cell of ours, the format's classes written
  std::size_t decided = 0, kept = 0;
};

// The obvious order, cell by cell: drop, map (ours 2 becomes the format's class 0, as
// ours 0 does), then decide what the format cannot hold.
Reference referenceExport(const ForeignSpec& spec, const TableDocument& doc,
                          const ExportOptions& options, int dropped) {
  std::vector<int> rank(kMaxClasses, kMaxClasses);
  int next = 0;
  for (const std::string& name : options.priority) rank[std::size_t(*doc.classes.indexOf(name))] = next++;
  for (int b = 0; b < kMaxClasses; ++b)
    if (rank[std::size_t(b)] == kMaxClasses) rank[std::size_t(b)] = next++;
  auto target = [](int b) { return b == 2 ? 0 : b; };
  Reference ref;
  for (std::uint32_t i = 0; i < std::uint32_t(kTableCells); ++i) {
    const ClassBits bits = doc.table.cell(i);
    std::uint32_t m = 0;
    int best = -1;
    for (int b = 0; b < doc.classes.size(); ++b) {
      if (!(bits & (1u << b)) || b == dropped) continue;
      m |= 1u << target(b);
      if (best < 0 || rank[std::size_t(b)] < rank[std::size_t(best)]) best = b;
    }
    if (spec.bitmask) {
      if (spec.singleClassReader && __builtin_popcount(m) >= 2) {
        if (options.ambiguous == AmbiguousPolicy::None) {
          m = 0;
          ++ref.decided;
        } else if (options.ambiguous == AmbiguousPolicy::Priority || !options.priority.empty()) {
          m = 1u << target(best);
          ++ref.decided;
        } else {
          ++ref.kept;
        }
      }
    } else if (m != 0) {
      bool exact = false;
      for (const ForeignValue& fv : spec.values) {
        std::uint32_t fm = 0;
        for (int c : fv.classes) fm |= 1u << c;
        exact |= fm == m;
      }
      if (!exact) {
        ++ref.decided;
        m = options.ambiguous != AmbiguousPolicy::None ? 1u << target(best) : 0;
      }
    }
    // B-Human's value for a set is 0x80 plus its members' bits, robotBlue's bit being
    // the flag itself: robotBlue with two or more others cannot be said (warned).
    if (spec.name == "bhuman" && (m & 0x80) && __builtin_popcount(m & 0x7f) >= 2) m &= 0x7f;
    ref.masks.push_back(m);
  }
  return ref;
}

// Any set of the classes, constant over the Y levels a coarser grid merges.
TableDocument randomTable(const ForeignSpec& spec, std::mt19937& rng) {
  std::vector<std::string> names;
  for (const ForeignClass& c : spec.classes)
    if (names.size() < 8) names.push_back(c.ours.front());
  TableDocument doc{ClassSet::fromNames(names).value(), ColorTable(), {}};
  const int yStep = spec.bitsY < 6 ? 1 << (6 - spec.bitsY) : 1;
  const auto mask = static_cast<ClassBits>((1u << names.size()) - 1);
  std::vector<ClassBits> cells(kTableCells, 0);
  for (int y = 0; y < kTableSide; y += yStep)
    for (int cb = 0; cb < kTableSide; ++cb)
      for (int cr = 0; cr < kTableSide; ++cr) {
        ClassBits v = rng() % 3 ? ClassBits(0) : static_cast<ClassBits>(rng() & mask);
        if (rng() % 2) v &= static_cast<ClassBits>(v | 0x06);  // many sets with the dropped
        for (int k = 0; k < yStep; ++k) cells[cellIndex(CellCoord{y + k, cb, cr})] = v;
      }
  doc.table = ColorTable(std::move(cells));
  return doc;
}

TEST(ForeignOrder, EveryFormatDropsAndMapsBeforeItDecidesAmbiguity) {
  // Each format through the public save and load, as a user's file goes.
  std::vector<std::pair<const ForeignSpec*, std::string>> specs{{&bhumanSpec(), "c64"}};
  for (const ForeignFormat* f : foreignFormats())
    specs.emplace_back(&f->spec, f->extensions.empty() ? "raw" : f->extensions.back());
  std::mt19937 rng(20);
  for (const auto& [spec, extension] : specs) {
    if (spec->classes.size() < 4) continue;
    const TableDocument doc = randomTable(*spec, rng);
    const std::string ours0 = doc.classes.at(0).name, ours2 = doc.classes.at(2).name;
    for (int policy = 0; policy < 4; ++policy) {
      SaveOptions save;
      save.format = spec->name;
      ExportOptions& options = save.exportOptions;
      options.mapping.drop = {doc.classes.at(1).name};
      options.mapping.pairs = {{spec->classes[0].name, ours0}, {spec->classes[0].name, ours2}};
      // None; Unasked with a list; Unasked alone (a .c64 keeps its sets); Priority alone
      // (the table's order, a .c64's sets resolved too: issue 30).
      options.ambiguous = policy == 0   ? AmbiguousPolicy::None
                          : policy == 3 ? AmbiguousPolicy::Priority
                                        : AmbiguousPolicy::Unasked;
      if (policy == 1) options.priority = {doc.classes.at(3).name, ours2};
      ConversionReport report;
      save.report = &report;
      ScratchDir dir;
      const std::string path = dir.file("t." + extension);
      auto saved = saveTable(path, doc, save);
      ASSERT_TRUE(saved.ok()) << spec->name << ": " << saved.error().message;
      LoadOptions load;
      load.format = spec->name;
      auto back = loadTable(path, load);
      ASSERT_TRUE(back.ok()) << spec->name << ": " << back.error().message;
      const Reference ref = referenceExport(*spec, doc, options, 1);
      std::size_t wrong = 0;
      for (std::uint32_t i = 0; i < std::uint32_t(kTableCells); ++i) {
        std::set<std::string> expected;
        for (std::size_t c = 0; c < spec->classes.size(); ++c)
          if (ref.masks[i] & (1u << c)) expected.insert(spec->classes[c].ours.front());
        wrong += classNamesOf(back->table.cell(i), back->classes) != expected;
      }
      EXPECT_EQ(wrong, 0u) << spec->name << " policy " << policy;
      // What the line and the warnings count is what was written, after the drop.
      std::size_t decided = 0;
      for (const auto& d : report.decided)
        if (d.policy == "--priority" || d.policy == "--ambiguous none") decided += d.cells;
      EXPECT_EQ(decided, ref.decided) << spec->name << " policy " << policy;
      const std::string keptLine = std::to_string(ref.kept) + " cells hold ambiguous sets";
      bool warned = false;
      for (const std::string& w : report.warnings) warned |= w.find(keptLine) != std::string::npos;
      for (const std::string& w : saved.value()) warned |= w.find(keptLine) != std::string::npos;
      EXPECT_EQ(warned, ref.kept > 0) << spec->name << " policy " << policy;
    }
  }
}

// The issue's own case: {skyblue, green} with skyblue dropped is green in the .c64,
// and the count is the .col's.
TEST(ForeignOrder, ADroppedMemberLeavesTheOtherInTheC64) {
  TableDocument doc;  // the default classes
  const int skyblue = *doc.classes.indexOf("skyblue"), green = *doc.classes.indexOf("green");
  (void)doc.table.setCell(7, static_cast<ClassBits>((1u << skyblue) | (1u << green)));
  (void)doc.table.setCell(8, static_cast<ClassBits>((1u << skyblue) | (1u << 0)));
  ExportOptions options;
  options.mapping.drop = {"skyblue"};
  options.ambiguous = AmbiguousPolicy::None;
  ConversionReport report;
  auto bytes = encodeC64(doc, "x.c64", options, &report);
  ASSERT_TRUE(bytes.ok()) << bytes.error().message;
  auto back = decodeC64(bytes.value(), "x.c64");
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(back->classes.describe(back->table.cell(7)), "green");
  EXPECT_EQ(back->classes.describe(back->table.cell(8)), "orange");
  EXPECT_TRUE(report.decided.empty());  // nothing was left to decide
}

}  // namespace
}  // namespace ctab::test
