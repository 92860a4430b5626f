// ctab diff A B: which cells two tables disagree on, per class. Exit code as diff(1):
// 0 when the cells are equal, 1 when they differ, 2 on bad usage or input.
#include <memory>
#include <nlohmann/json.hpp>

#include "ctab/table_comparison.h"
#include "ctab/table_io.h"

#include "command.h"

namespace ctab::cli {
namespace {

constexpr int kExitDiffer = 1;

struct DiffOptions {
  std::string a, b;
  bool json = false;
  bool byBit = false;
};

// Tables of different class sets (or the same classes in another order): compared by
// name, the classes only one has listed.
int runNamedDiff(const DiffOptions& options, const TableDocument& a, const TableDocument& b) {
  const NamedComparison comparison = compareTablesByName(a, b);
  if (options.json) {
    nlohmann::ordered_json classes = nlohmann::ordered_json::array(),
                           onlyA = nlohmann::ordered_json::array(),
                           onlyB = nlohmann::ordered_json::array();
    for (const NamedComparison::Class& c : comparison.classes) {
      classes.push_back({{"class", c.name},
                         {"gained", c.gained},
                         {"lost", c.lost},
                         {"in_a", c.inA},
                         {"in_b", c.inB}});
      if (!c.inB) onlyA.push_back(c.name);
      if (!c.inA) onlyB.push_back(c.name);
    }
    nlohmann::ordered_json out = {{"a", options.a},
                                  {"b", options.b},
                                  {"compared", "by name"},
                                  {"changed_cells", comparison.changedCells},
                                  {"same_classes", comparison.sameNames()},
                                  {"only_in_a", onlyA},
                                  {"only_in_b", onlyB},
                                  {"classes", classes}};
    std::printf("%s\n", out.dump(2).c_str());
  } else {
    std::printf("%s", describeNamedComparison(comparison).c_str());
  }
  return comparison.changedCells == 0 && comparison.sameNames() ? kExitOk : kExitDiffer;
}

int runDiff(const DiffOptions& options) {
  auto a = readTable(options.a);
  if (!a) return fail(a.error().message);
  auto b = readTable(options.b);
  if (!b) return fail(b.error().message);
  if (!options.byBit && a->classes != b->classes) return runNamedDiff(options, a.value(), b.value());
  const TableComparison comparison = compareTables(a->table, b->table);
  const ChangeList& changes = comparison.changes;
  const auto& gained = comparison.gained;
  const auto& lost = comparison.lost;
  const ClassSet& names = b->classes.size() >= a->classes.size() ? b->classes : a->classes;
  if (options.json) {
    nlohmann::ordered_json classes = nlohmann::ordered_json::array();
    for (int k = 0; k < names.size(); ++k)
      classes.push_back({{"class", names.at(k).name},
                         {"gained", gained[std::size_t(k)]},
                         {"lost", lost[std::size_t(k)]}});
    nlohmann::ordered_json out = {{"a", options.a},
                                  {"b", options.b},
                                  {"compared", "by bit"},
                                  {"changed_cells", changes.size()},
                                  {"same_classes", a->classes == b->classes},
                                  {"classes", classes}};
    std::printf("%s\n", out.dump(2).c_str());
  } else {
    const std::string text = describeComparison(comparison, names);
    const std::size_t firstLine = text.find('\n') + 1;
    std::printf("%s", text.substr(0, firstLine).c_str());
    if (a->classes != b->classes)
      std::printf("class sets differ: %s / %s\n",
                  a->classes.describe(a->classes.validBits()).c_str(),
                  b->classes.describe(b->classes.validBits()).c_str());
    std::printf("%s", text.substr(firstLine).c_str());
  }
  return changes.empty() && a->classes == b->classes ? kExitOk : kExitDiffer;
}

}  // namespace

Command addDiffCommand(CLI::App& app) {
  auto options = std::make_shared<DiffOptions>();
  CLI::App* sub = app.add_subcommand(
      "diff",
      "Compare two tables cell by cell: exit 0 when equal, 1 when they differ. Tables of "
      "different classes (or the same in another order) are compared by class name, the "
      "classes only one has listed.");
  sub->add_option("A", options->a, "First table")->required();
  sub->add_option("B", options->b, "Second table")->required();
  sub->add_flag("--json", options->json, "Print JSON instead of text");
  sub->add_flag("--by-bit", options->byBit,
                "Compare bit positions, not class names, under the larger table's names");
  return {sub, [options]() { return runDiff(*options); }};
}

}  // namespace ctab::cli
