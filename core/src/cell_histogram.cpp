#include "ctab/cell_histogram.h"

namespace ctab {

namespace {

// Each pixel's cell straight from its row, no call a pixel: a live frame is counted
// 30 times a second.
void countRow(const std::uint8_t* row, int pixels, std::uint32_t* counts) {
  for (int x = 0; x < pixels; ++x, row += 3)
    ++counts[cellIndex(row[0], row[1], row[2])];
}

void countYuyvRow(const std::uint8_t* row, int pixels, std::uint32_t* counts) {
  int x = 0;
  for (; x + 1 < pixels; x += 2, row += 4) {
    ++counts[cellIndex(row[0], row[1], row[3])];
    ++counts[cellIndex(row[2], row[1], row[3])];
  }
  if (x < pixels) ++counts[cellIndex(row[0], row[1], row[3])];
}

void countMacroPixelRow(const std::uint8_t* row, int pixels, std::uint32_t* counts) {
  for (int x = 0; x < pixels; ++x, row += 4)
    ++counts[cellIndex(row[0], row[1], row[3])];
}

}  // namespace

std::vector<std::uint32_t> cellHistogram(const ImageView& image) {
  std::vector<std::uint32_t> counts(kTableCells, 0);
  for (int y = 0; y < image.height; ++y) {
    const std::uint8_t* row = image.row(y);
    switch (image.format) {
      case PixelFormat::Ycbcr444:
        countRow(row, image.width, counts.data());
        break;
      case PixelFormat::Yuyv422:
        countYuyvRow(row, image.width, counts.data());
        break;
      case PixelFormat::YuyvMacroPixel:
        countMacroPixelRow(row, image.width, counts.data());
        break;
    }
  }
  return counts;
}

void levelHistogram(const ImageView& image, int level, std::vector<std::uint32_t>& counts) {
  counts.assign(std::size_t(kTableSide) * kTableSide, 0);
  const auto count = [&](std::uint8_t y, std::uint8_t cb, std::uint8_t cr) {
    if (y >> 2 == level) ++counts[std::size_t(cb >> 2) << 6 | std::size_t(cr >> 2)];
  };
  for (int y = 0; y < image.height; ++y) {
    const std::uint8_t* row = image.row(y);
    switch (image.format) {
      case PixelFormat::Ycbcr444:
        for (int x = 0; x < image.width; ++x, row += 3)
          count(row[0], row[1], row[2]);
        break;
      case PixelFormat::Yuyv422:
        for (int x = 0; x < image.width; ++x)
          count(row[2 * x], row[4 * (x / 2) + 1], row[4 * (x / 2) + 3]);
        break;
      case PixelFormat::YuyvMacroPixel:
        for (int x = 0; x < image.width; ++x, row += 4)
          count(row[0], row[1], row[3]);
        break;
    }
  }
}

}  // namespace ctab
