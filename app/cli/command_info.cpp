// ctab info FILE [--json]: what a table holds, for people and for scripts.
#include <algorithm>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>

#include "ctab/table_io.h"

#include "command.h"

namespace ctab::cli {
namespace {

struct InfoOptions {
  std::string file;
  std::string classes;
  std::string format;
  std::string table;
  bool json = false;
};

nlohmann::json toJson(const std::string& path, const FileFormat& format, const TableSet& set,
                      const TableDocument& doc, const TableStats& stats,
                      const std::vector<std::string>& warnings) {
  nlohmann::json classes = nlohmann::json::array();
  for (int c = 0; c < doc.classes.size(); ++c)
    classes.push_back({{"bit", c},
                       {"name", doc.classes.at(c).name},
                       {"color", toHex(doc.classes.at(c).color)},
                       {"cells", stats.exact[c]},
                       {"in_ambiguous", stats.inAmbiguous[c]}});
  nlohmann::json sets = nlohmann::json::array();
  for (const auto& [bits, cells] : stats.ambiguousSets)
    sets.push_back({{"set", doc.classes.describe(bits)}, {"bits", bits}, {"cells", cells}});
  nlohmann::json tables = nlohmann::json::array();
  for (const NamedTable& t : set.tables)
    tables.push_back({{"name", t.name},
                      {"classified_cells", kTableCells - computeStats(t.table).none},
                      {"metadata", t.metadata}});
  return {{"file", path},           {"format", format.title()}, {"tables", tables},
          {"classes", classes},     {"none", stats.none},       {"ambiguous", stats.ambiguous},
          {"ambiguous_sets", sets}, {"metadata", doc.metadata}, {"warnings", warnings}};
}

void printText(const std::string& path, const FileFormat& format, const TableSet& set,
               const std::string& shown, const TableDocument& doc, const TableStats& stats) {
  std::printf("%s: %s\n", path.c_str(), format.title().c_str());
  // Columns as wide as their longest entry: class names run to 32 characters.
  int tableWidth = 16, nameWidth = 12, setWidth = 24;
  for (const NamedTable& t : set.tables) tableWidth = std::max(tableWidth, int(t.name.size()));
  for (int c = 0; c < doc.classes.size(); ++c)
    nameWidth = std::max(nameWidth, int(doc.classes.at(c).name.size()));
  for (const auto& entry : stats.ambiguousSets)
    setWidth = std::max(setWidth, int(doc.classes.describe(entry.first).size()));
  if (set.tables.size() > 1 || !set.tables[0].name.empty()) {
    std::printf("tables: %zu\n", set.tables.size());
    for (const NamedTable& t : set.tables)
      std::printf("  %-*s %8u classified cells%s\n", tableWidth, t.name.c_str(),
                  kTableCells - computeStats(t.table).none,
                  t.name == shown || (shown.empty() && &t == &set.tables[0]) ? "  (below)" : "");
  }
  std::printf("classes: %d\n", doc.classes.size());
  std::printf("  %-3s  %-*s %-8s %8s %13s\n", "bit", nameWidth, "name", "colour", "cells",
              "in ambiguous");
  for (int c = 0; c < doc.classes.size(); ++c)
    std::printf("  %-3d  %-*s %-8s %8u %13u\n", c, nameWidth, doc.classes.at(c).name.c_str(),
                toHex(doc.classes.at(c).color).c_str(), stats.exact[c], stats.inAmbiguous[c]);
  std::printf("none: %u\n", stats.none);
  std::printf("ambiguous: %u\n", stats.ambiguous);
  for (const auto& [bits, cells] : stats.ambiguousSets)
    std::printf("  %-*s %8u\n", setWidth, doc.classes.describe(bits).c_str(), cells);
  std::printf("metadata:%s\n", doc.metadata.empty() ? " none" : "");
  for (const auto& [key, value] : doc.metadata)
    std::printf("  %s: %s\n", key.c_str(), value.c_str());
}

}  // namespace

Command addInfoCommand(CLI::App& app) {
  auto options = std::make_shared<InfoOptions>();
  CLI::App* sub = app.add_subcommand(
      "info", "Print a table's classes, cells per class, ambiguous cells and metadata.");
  sub->add_option("FILE", options->file,
                  "Table: .ctab, .c64, .raw, .cdt or another team's (see ctab convert)")
      ->required();
  sub->add_option("--format", options->format,
                  "Format where the name cannot tell (e.g. upenn for a UPennalizers .raw)");
  sub->add_option("--classes", options->classes,
                  "Class names, comma-separated, lowest bit first (for .raw; replaces others')");
  sub->add_option("--table", options->table,
                  "Of a .ctab holding several tables, the one whose cells are counted (default: "
                  "the first)");
  sub->add_flag("--json", options->json, "Print JSON instead of text");
  return {sub, [options]() {
            auto load = loadOptionsFromClassesFlag(options->classes);
            if (!load) return fail(load.error().message);
            FileFormat format;
            load->format = options->format;
            load->formatRead = &format;
            std::vector<std::string> warnings;
            auto set = readTableSet(options->file, load.value(), nullptr, &warnings);
            if (!set) return fail(set.error().message);
            auto doc = tableNamed(set.value(), options->table, options->file);
            if (!doc) return fail(doc.error().message);
            const TableStats stats = computeStats(doc->table);
            if (options->json)
              std::printf(
                  "%s\n",
                  toJson(options->file, format, set.value(), doc.value(), stats, warnings)
                      .dump(2)
                      .c_str());
            else
              printText(options->file, format, set.value(), options->table, doc.value(), stats);
            return kExitOk;
          }};
}

}  // namespace ctab::cli
