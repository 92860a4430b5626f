// What the foreign-format tests share: the spec's worked example, writing and reading
// through the public save and load, random tables a format can hold exactly.
#pragma once

#include <gtest/gtest.h>
#include <random>

#include "ctab/formats/foreign_formats.h"
#include "ctab/table_io.h"

#include "class_names.h"
#include "test_support.h"

namespace ctab::test {

inline constexpr std::uint32_t kOrangeCell = 104370;  // (25, 30, 50)

inline TableDocument oneOrangeCell() {
  TableDocument doc{ClassSet::fromNames({"orange"}).value(), ColorTable(), {}};
  (void)doc.table.setCell(kOrangeCell, 1);
  return doc;
}

// The bytes an export wrote, exported through the public save.
inline Bytes exported(const std::string& name, const TableDocument& doc,
                      const SaveOptions& options = {}, ConversionReport* report = nullptr) {
  ScratchDir dir;
  const std::string path = dir.file(name);
  SaveOptions o = options;
  o.report = report;
  auto saved = saveTable(path, doc, o);
  EXPECT_TRUE(saved.ok()) << saved.error().message;
  return readFileBytes(path).value();
}

// Every offset of `bytes` whose value is not `background`.
inline std::vector<std::pair<std::size_t, int>> differing(const Bytes& bytes, int background) {
  std::vector<std::pair<std::size_t, int>> out;
  for (std::size_t i = 0; i < bytes.size(); ++i)
    if (bytes[i] != background) out.emplace_back(i, bytes[i]);
  return out;
}

inline Result<TableDocument> loaded(const std::string& name, const Bytes& bytes,
                                    LoadOptions options = {}) {
  ScratchDir dir;
  test::writeBytes(dir.file(name), bytes);
  return loadTable(dir.file(name), options);
}

// The spec's eight sub-cells of the Studio cell in a 128^3 grid.
inline std::vector<std::pair<std::size_t, int>> subCells(std::vector<std::size_t> offsets,
                                                         int value) {
  std::vector<std::pair<std::size_t, int>> out;
  for (std::size_t o : offsets)
    out.emplace_back(o, value);
  return out;
}

// A random table over classes the format has, in ambiguous sets only where it can
// store them, constant over the cells its grid cannot tell apart.
inline TableDocument randomTableFor(const ForeignSpec& spec, std::mt19937& rng) {
  std::vector<std::string> names;
  for (const ForeignClass& c : spec.classes)
    if (names.size() < 8) names.push_back(c.ours.front());
  TableDocument doc{ClassSet::fromNames(names).value(), ColorTable(), {}};
  std::vector<ClassBits> allowed;  // cell values the format stores exactly
  const int n = static_cast<int>(names.size());
  if (spec.bitmask) {
    for (int v = 1; v < (1 << n); ++v)
      allowed.push_back(static_cast<ClassBits>(v));
  } else {
    for (const ForeignValue& fv : spec.values) {
      ClassBits bits = 0;
      bool fits = true;
      for (int c : fv.classes) {
        fits &= c < n;
        if (c < n) bits = static_cast<ClassBits>(bits | (1u << c));
      }
      if (fits) allowed.push_back(bits);
    }
  }
  std::uniform_int_distribution<std::size_t> pick(0, allowed.size() - 1);
  std::uniform_real_distribution<double> unit(0, 1);
  const int yStep = spec.bitsY < 6 ? 1 << (6 - spec.bitsY) : 1;
  std::vector<ClassBits> cells(kTableCells, 0);
  for (int y = 0; y < kTableSide; y += yStep)
    for (int cb = 0; cb < kTableSide; ++cb)
      for (int cr = 0; cr < kTableSide; ++cr) {
        const ClassBits v = unit(rng) < 0.3 ? allowed[pick(rng)] : ClassBits{0};
        for (int k = 0; k < yStep; ++k)
          cells[cellIndex(CellCoord{y + k, cb, cr})] = v;
      }
  doc.table = ColorTable(std::move(cells));
  return doc;
}

// Equal cells by class names, whatever bits the names sit on.
inline void expectSameCellsByName(const TableDocument& a, const TableDocument& b,
                                  const std::string& what) {
  std::size_t wrong = 0;
  for (std::uint32_t i = 0; i < static_cast<std::uint32_t>(kTableCells); ++i)
    if (classNamesOf(a.table.cell(i), a.classes) != classNamesOf(b.table.cell(i), b.classes))
      ++wrong;
  EXPECT_EQ(wrong, 0u) << what;
}

}  // namespace ctab::test
