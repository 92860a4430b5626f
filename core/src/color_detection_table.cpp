#include "ctab/color_detection_table.h"

#include <algorithm>

namespace ctab {
namespace {

constexpr int kCellWidth = 256 / kTableSide;  // 8-bit values per table cell: 4

// The cells whose 8-bit range [4k, 4k+3] meets [lo, hi].
void cellRangeMeeting(int lo, int hi, int& first, int& last) {
  first = lo / kCellWidth;
  last = hi / kCellWidth;
}

}  // namespace

ColorDetectionTable::ColorDetectionTable(ClassSet classes) : classes_(std::move(classes)) {}

ColorDetectionTable ColorDetectionTable::fromColors(ClassSet classes, int classIndex,
                                                    const std::vector<Ycbcr>& colours) {
  ColorDetectionTable cdt(std::move(classes));
  for (const Ycbcr& c : colours)
    cdt.addColor(classIndex, c);
  return cdt;
}

ColorDetectionTable ColorDetectionTable::fromTable(const ColorTable& table, ClassSet classes) {
  ColorDetectionTable cdt(std::move(classes));
  const int levelCells = kTableSide / kCdtLevels;  // table Y cells per level: 2
  for (int c = 0; c < cdt.classes_.size(); ++c) {
    const ClassBits bit = static_cast<ClassBits>(1u << c);
    for (int level = 0; level < kCdtLevels; ++level) {
      int cbLo = kTableSide, cbHi = -1, crLo = kTableSide, crHi = -1;
      for (int y = level * levelCells; y < (level + 1) * levelCells; ++y)
        for (int cb = 0; cb < kTableSide; ++cb)
          for (int cr = 0; cr < kTableSide; ++cr) {
            if (!(table.cell(CellCoord{y, cb, cr}) & bit)) continue;
            cbLo = std::min(cbLo, cb);
            cbHi = std::max(cbHi, cb);
            crLo = std::min(crLo, cr);
            crHi = std::max(crHi, cr);
          }
      if (cbHi < 0) continue;
      cdt.rects_[c][level] = CdtRect{static_cast<std::uint8_t>(cbLo * kCellWidth),
                                     static_cast<std::uint8_t>(cbHi * kCellWidth + 3),
                                     static_cast<std::uint8_t>(crLo * kCellWidth),
                                     static_cast<std::uint8_t>(crHi * kCellWidth + 3)};
    }
  }
  return cdt;
}

const std::optional<CdtRect>& ColorDetectionTable::rect(int classIndex, int level) const {
  return rects_.at(static_cast<std::size_t>(classIndex)).at(static_cast<std::size_t>(level));
}

void ColorDetectionTable::setRect(int classIndex, int level, std::optional<CdtRect> rect) {
  rects_.at(static_cast<std::size_t>(classIndex)).at(static_cast<std::size_t>(level)) = rect;
}

void ColorDetectionTable::addColor(int classIndex, Ycbcr colour) {
  auto& slot = rects_.at(static_cast<std::size_t>(classIndex))[cdtLevel(colour.y)];
  if (!slot) {
    slot = CdtRect{colour.cb, colour.cb, colour.cr, colour.cr};
    return;
  }
  slot->cbMin = std::min(slot->cbMin, colour.cb);
  slot->cbMax = std::max(slot->cbMax, colour.cb);
  slot->crMin = std::min(slot->crMin, colour.cr);
  slot->crMax = std::max(slot->crMax, colour.cr);
}

bool ColorDetectionTable::deleteColor(int classIndex, Ycbcr colour) {
  auto& slot = rects_.at(static_cast<std::size_t>(classIndex))[cdtLevel(colour.y)];
  if (!slot || !slot->contains(colour.cb, colour.cr)) return false;
  const CdtRect r = *slot;
  const int cb = colour.cb, cr = colour.cr;
  // The four cuts, in tie-breaking order, with the area each keeps.
  const int keptArea[4] = {(r.cbMax - cb) * r.height(), (cb - r.cbMin) * r.height(),
                           r.width() * (r.crMax - cr), r.width() * (cr - r.crMin)};
  const int best = static_cast<int>(std::max_element(keptArea, keptArea + 4) - keptArea);
  if (keptArea[best] == 0) {
    slot.reset();
    return true;
  }
  CdtRect cut = r;
  switch (best) {
    case 0:
      cut.cbMin = static_cast<std::uint8_t>(cb + 1);
      break;
    case 1:
      cut.cbMax = static_cast<std::uint8_t>(cb - 1);
      break;
    case 2:
      cut.crMin = static_cast<std::uint8_t>(cr + 1);
      break;
    default:
      cut.crMax = static_cast<std::uint8_t>(cr - 1);
      break;
  }
  slot = cut;
  return true;
}

ColorTable ColorDetectionTable::rasterize() const {
  std::vector<ClassBits> cells(kTableCells, 0);
  const int levelCells = kTableSide / kCdtLevels;
  for (int c = 0; c < classes_.size(); ++c) {
    const ClassBits bit = static_cast<ClassBits>(1u << c);
    for (int level = 0; level < kCdtLevels; ++level) {
      const auto& r = rects_[c][level];
      if (!r) continue;
      int cb0, cb1, cr0, cr1;
      cellRangeMeeting(r->cbMin, r->cbMax, cb0, cb1);
      cellRangeMeeting(r->crMin, r->crMax, cr0, cr1);
      for (int y = level * levelCells; y < (level + 1) * levelCells; ++y)
        for (int cb = cb0; cb <= cb1; ++cb)
          for (int cr = cr0; cr <= cr1; ++cr)
            cells[cellIndex(CellCoord{y, cb, cr})] |= bit;
    }
  }
  return ColorTable(std::move(cells));
}

}  // namespace ctab
