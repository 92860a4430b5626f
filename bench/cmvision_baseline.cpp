#include "cmvision_baseline.h"

#include <algorithm>

namespace ctab::bench {

void CmvisionBaseline::process(const ImageView& image, const ColorTable& table) {
  const int w = image.width, h = image.height;
  classes_.width = w;
  classes_.height = h;
  classes_.pixels.resize(static_cast<std::size_t>(w) * h);
  // Classification: one table lookup per pixel, index from three shifts.
  const ClassBits* lut = table.data();
  for (int y = 0; y < h; ++y) {
    const std::uint8_t* src = image.row(y);
    ClassBits* dst = &classes_.pixels[static_cast<std::size_t>(y) * w];
    for (int x = 0; x < w; ++x, src += 3)
      dst[x] = lut[cellIndex(src[0], src[1], src[2])];
  }
  // Runs of every class, background included, as CMVision encodes them.
  runs_.clear();
  rowStart_.assign(static_cast<std::size_t>(h) + 1, 0);
  for (int y = 0; y < h; ++y) {
    rowStart_[static_cast<std::size_t>(y)] = static_cast<int>(runs_.size());
    const ClassBits* row = &classes_.pixels[static_cast<std::size_t>(y) * w];
    int x = 0;
    while (x < w) {
      const int start = x;
      const ClassBits c = row[x];
      while (x < w && row[x] == c)
        ++x;
      runs_.push_back({static_cast<std::int16_t>(start), static_cast<std::int16_t>(x - start),
                       static_cast<std::int16_t>(y), c, static_cast<int>(runs_.size())});
    }
  }
  rowStart_[static_cast<std::size_t>(h)] = static_cast<int>(runs_.size());
  auto find = [&](int i) {
    int root = i;
    while (runs_[static_cast<std::size_t>(root)].parent != root)
      root = runs_[static_cast<std::size_t>(root)].parent;
    while (runs_[static_cast<std::size_t>(i)].parent != root) {
      const int next = runs_[static_cast<std::size_t>(i)].parent;
      runs_[static_cast<std::size_t>(i)].parent = root;
      i = next;
    }
    return root;
  };
  // Connect components: overlapping runs of equal class in successive rows.
  for (int y = 1; y < h; ++y) {
    int a = rowStart_[static_cast<std::size_t>(y - 1)], b = rowStart_[static_cast<std::size_t>(y)];
    const int aEnd = b, bEnd = rowStart_[static_cast<std::size_t>(y + 1)];
    while (a < aEnd && b < bEnd) {
      const CmvRun& ra = runs_[static_cast<std::size_t>(a)];
      const CmvRun& rb = runs_[static_cast<std::size_t>(b)];
      if (ra.cls == rb.cls) {
        const int pa = find(a), pb = find(b);
        if (pa < pb)
          runs_[static_cast<std::size_t>(pb)].parent = pa;
        else if (pb < pa)
          runs_[static_cast<std::size_t>(pa)].parent = pb;
      }
      if (ra.x + ra.width < rb.x + rb.width)
        ++a;
      else
        ++b;
    }
  }
  // Extract regions: statistics per root, background skipped.
  regions_.clear();
  regionOf_.resize(runs_.size());
  for (std::size_t i = 0; i < runs_.size(); ++i) {
    const CmvRun& r = runs_[i];
    const int root = find(static_cast<int>(i));
    if (r.cls == 0) continue;
    if (root == static_cast<int>(i)) {
      regionOf_[i] = static_cast<int>(regions_.size());
      regions_.push_back({r.cls, 0, r.x, r.y, r.x + r.width - 1, r.y, 0, 0});
    } else {
      regionOf_[i] = regionOf_[static_cast<std::size_t>(root)];
    }
    CmvRegion& g = regions_[static_cast<std::size_t>(regionOf_[i])];
    g.area += r.width;
    g.x0 = std::min<int>(g.x0, r.x);
    g.x1 = std::max<int>(g.x1, r.x + r.width - 1);
    g.y1 = r.y;
    g.cx += (r.x + (r.width - 1) / 2.0) * r.width;
    g.cy += static_cast<double>(r.y) * r.width;
  }
  for (CmvRegion& g : regions_) {
    g.cx /= g.area;
    g.cy /= g.area;
  }
}

}  // namespace ctab::bench
