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

CdtRect moveEdge(CdtRect rect, CdtEdge edge, int value) {
  const auto to8 = [](int v) { return static_cast<std::uint8_t>(v); };
  switch (edge) {
    case CdtEdge::CbMin:
      rect.cbMin = to8(std::clamp(value, 0, int(rect.cbMax)));
      break;
    case CdtEdge::CbMax:
      rect.cbMax = to8(std::clamp(value, int(rect.cbMin), 255));
      break;
    case CdtEdge::CrMin:
      rect.crMin = to8(std::clamp(value, 0, int(rect.crMax)));
      break;
    case CdtEdge::CrMax:
      rect.crMax = to8(std::clamp(value, int(rect.crMin), 255));
      break;
  }
  return rect;
}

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
  return deleteRange(classIndex, cdtLevel(colour.y),
                     CdtRect{colour.cb, colour.cb, colour.cr, colour.cr});
}

namespace {
CdtRect cellRange(std::uint32_t cell) {
  const CellCoord c = cellCoord(cell);
  const auto lo = [](int v) { return static_cast<std::uint8_t>(v * kCellWidth); };
  const auto hi = [](int v) { return static_cast<std::uint8_t>(v * kCellWidth + kCellWidth - 1); };
  return CdtRect{lo(c.cb), hi(c.cb), lo(c.cr), hi(c.cr)};
}
int cellLevel(std::uint32_t cell) {
  return cdtLevelOfCellY(cellCoord(cell).y);
}
bool meets(const CdtRect& a, const CdtRect& b) {
  return a.cbMin <= b.cbMax && b.cbMin <= a.cbMax && a.crMin <= b.crMax && b.crMin <= a.crMax;
}
}  // namespace

void ColorDetectionTable::addCell(int classIndex, std::uint32_t cell) {
  const CdtRect range = cellRange(cell);
  const auto& slot = rects_.at(static_cast<std::size_t>(classIndex))[cellLevel(cell)];
  // The range's colour nearest to the rectangle: each coordinate clamped into the range.
  const std::uint8_t cb = slot ? std::clamp(slot->cbMin, range.cbMin, range.cbMax) : range.cbMin;
  const std::uint8_t cr = slot ? std::clamp(slot->crMin, range.crMin, range.crMax) : range.crMin;
  const std::uint8_t y = static_cast<std::uint8_t>(cellCoord(cell).y * kCellWidth);
  addColor(classIndex, Ycbcr{y, cb, cr});
}

bool ColorDetectionTable::deleteCell(int classIndex, std::uint32_t cell) {
  return deleteRange(classIndex, cellLevel(cell), cellRange(cell));
}

bool ColorDetectionTable::deleteRange(int classIndex, int level, const CdtRect& range) {
  auto& slot = rects_.at(static_cast<std::size_t>(classIndex)).at(static_cast<std::size_t>(level));
  if (!slot || !meets(*slot, range)) return false;
  const CdtRect r = *slot;
  // The four cuts, in tie-breaking order, with the area each keeps (none where the
  // range reaches the rectangle's side).
  const int keptArea[4] = {std::max(0, r.cbMax - range.cbMax) * r.height(),
                           std::max(0, range.cbMin - r.cbMin) * r.height(),
                           r.width() * std::max(0, r.crMax - range.crMax),
                           r.width() * std::max(0, range.crMin - r.crMin)};
  const int best = static_cast<int>(std::max_element(keptArea, keptArea + 4) - keptArea);
  if (keptArea[best] == 0) {
    slot.reset();
    return true;
  }
  CdtRect cut = r;
  switch (best) {
    case 0:
      cut.cbMin = static_cast<std::uint8_t>(range.cbMax + 1);
      break;
    case 1:
      cut.cbMax = static_cast<std::uint8_t>(range.cbMin - 1);
      break;
    case 2:
      cut.crMin = static_cast<std::uint8_t>(range.crMax + 1);
      break;
    default:
      cut.crMax = static_cast<std::uint8_t>(range.crMin - 1);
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
