#include "ctab/table_document.h"

#include <ctime>

namespace ctab {

ClassBits unknownBits(const TableDocument& doc) {
  ClassBits used = 0;
  const ClassBits* cells = doc.table.data();
  for (int i = 0; i < kTableCells; ++i)
    used = static_cast<ClassBits>(used | cells[i]);
  return static_cast<ClassBits>(used & ~doc.classes.validBits());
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
