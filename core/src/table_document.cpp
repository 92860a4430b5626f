#include "ctab/table_document.h"

#include <algorithm>

#include <ctime>

namespace ctab {

ClassBits unknownBits(const TableDocument& doc) {
  ClassBits used = 0;
  const ClassBits* cells = doc.table.data();
  for (int i = 0; i < kTableCells; ++i)
    used = static_cast<ClassBits>(used | cells[i]);
  return static_cast<ClassBits>(used & ~doc.classes.validBits());
}

std::optional<std::size_t> TableSet::indexOf(const std::string& name) const {
  for (std::size_t i = 0; i < tables.size(); ++i)
    if (tables[i].name == name) return i;
  return std::nullopt;
}

std::string TableSet::names() const {
  std::string out;
  for (const NamedTable& t : tables)
    out += (out.empty() ? "" : ", ") + (t.name.empty() ? std::string("(unnamed)") : t.name);
  return out;
}

bool CalibrationClick::operator==(const CalibrationClick& o) const {
  return frame == o.frame && x == o.x && y == o.y && radius == o.radius && classBit == o.classBit &&
         colours.size() == o.colours.size() &&
         std::equal(colours.begin(), colours.end(), o.colours.begin(),
                    [](const Ycbcr& a, const Ycbcr& b) { return a.y == b.y && a.cb == b.cb && a.cr == b.cr; });
}

TableDocument documentOf(const TableSet& set, std::size_t index) {
  TableDocument doc{set.classes, set.tables.at(index).table, set.metadata, set.tables[index].clicks};
  for (const auto& [key, value] : set.tables[index].metadata)
    doc.metadata[key] = value;
  return doc;
}

TableSet setOf(const TableDocument& doc, const std::string& name) {
  return TableSet{doc.classes, doc.metadata, {NamedTable{name, doc.table, {}, doc.clicks}}};
}

std::optional<std::string> invalidTableName(const TableSet& set, const std::string& name) {
  if (name.empty()) return std::string("a table of a set needs a name");
  if (auto bad = invalidClassName(name)) {
    std::string why = *bad;  // "class name '...' ..." said of a table
    return why.replace(0, 5, "table");
  }
  if (set.indexOf(name)) return "two tables are called '" + name + "'";
  return std::nullopt;
}

void stampCreatedIfMissing(Metadata& metadata) {
  if (metadata.count("created")) return;
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &utc);
  metadata["created"] = buf;
}

}  // namespace ctab
