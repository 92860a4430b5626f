#include "ctab/autocalibration.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace ctab {
namespace {

constexpr float kFar = 1e30f;  // "no sample": large, finite, so differences stay numbers

// One line of the squared distance transform with weight w (Felzenszwalb & Huttenlocher
// 2012): d[p] = min over q of f[q] + w (p - q)^2 for p, q in [0, n), by the lower
// envelope of parabolas. Entries of kFar are no seeds: their parabolas never win where
// a seed is, so only the seeds are put in the envelope. Values above `cut` (beyond
// every decision's reach) become kFar: fewer seeds for the next axis, and the same
// values within reach, whose nearest seed is never above the cut. Both lines' values
// lie `step` apart.
void transformLine(const float* f, float* d, int n, float w, float cut, std::size_t step) {
  std::array<int, kTableSide> v;  // only entries written before are read
  std::array<float, kTableSide + 1> z;
  int first = -1;
  for (int q = 0; q < n && first < 0; ++q)
    if (f[std::size_t(q) * step] < kFar) first = q;
  if (first < 0) {  // nothing on this line
    for (int p = 0; p < n; ++p)
      d[std::size_t(p) * step] = kFar;
    return;
  }
  int k = 0;
  v[0] = first;
  z[0] = -std::numeric_limits<float>::infinity();
  z[1] = std::numeric_limits<float>::infinity();
  for (int q = first + 1; q < n; ++q) {
    if (f[std::size_t(q) * step] >= kFar) continue;
    float s;
    while (true) {  // z[0] is -infinity: the loop ends at k = 0 at the latest
      const int r = v[std::size_t(k)];
      s = ((f[std::size_t(q) * step] + w * float(q * q)) -
           (f[std::size_t(r) * step] + w * float(r * r))) /
          (2.0f * w * float(q - r));
      if (s > z[std::size_t(k)]) break;
      --k;
    }
    ++k;
    v[std::size_t(k)] = q;
    z[std::size_t(k)] = s;
    z[std::size_t(k) + 1] = std::numeric_limits<float>::infinity();
  }
  k = 0;
  for (int p = 0; p < n; ++p) {
    while (z[std::size_t(k) + 1] < p)
      ++k;
    const int r = v[std::size_t(k)];
    const float value = f[std::size_t(r) * step] + w * float((p - r) * (p - r));
    d[std::size_t(p) * step] = value > cut ? kFar : value;
  }
}

// transformLine on `lines` adjacent lines whose `n` values lie `stride` apart (a
// field's Cb or Y axis), 16 lines at a time: a block's values are copied out and back
// a row of 16 at a time and transformed down its columns. One line at a time read 64
// cache lines for one value each (the Y axis's values are 16 KB apart), which was
// 80 % of the worst case's time.
void transformAcross(float* base, int n, std::size_t stride, std::size_t lines, float w,
                     float cut) {
  constexpr std::size_t kBlock = 16;
  std::array<std::array<float, kBlock>, kTableSide> in, out;
  for (std::size_t first = 0; first < lines; first += kBlock) {
    const std::size_t count = std::min(kBlock, lines - first);
    for (int i = 0; i < n; ++i)
      std::copy_n(base + std::size_t(i) * stride + first, count, in[std::size_t(i)].begin());
    for (std::size_t j = 0; j < count; ++j)
      transformLine(&in[0][j], &out[0][j], n, w, cut, kBlock);
    for (int i = 0; i < n; ++i)
      std::copy_n(out[std::size_t(i)].begin(), count, base + std::size_t(i) * stride + first);
  }
}

// The chroma axes' transform (weight 1) by brute force over the offsets that can
// matter: a value within the cut comes from a seed at most sqrt(cut) cells away, so
// the minimum over that window is exact wherever it is kept. Exact arithmetic (the
// values are sums of squares of small numbers), so it gives the envelope's values; as
// plain loops over contiguous values the compiler vectorises it, which the envelope
// cannot be: where the seeds are dense it is 10x faster.

// Along Cr: one line of `n` contiguous values, in place.
void chromaLine(float* line, int n, int window, float cut) {
  if (std::all_of(line, line + n, [](float v) { return v >= kFar; })) return;
  window = std::min(window, n - 1);
  std::array<float, 3 * kTableSide> padded;  // kFar beyond both ends
  std::fill(padded.begin(), padded.begin() + n + 2 * window, kFar);
  std::copy(line, line + n, padded.begin() + window);
  std::array<float, kTableSide> best;
  std::fill(best.begin(), best.begin() + n, kFar);
  for (int o = -window; o <= window; ++o) {
    const float* from = padded.data() + window + o;
    const float add = float(o * o);
    for (int p = 0; p < n; ++p)
      best[std::size_t(p)] = std::min(best[std::size_t(p)], from[p] + add);
  }
  for (int p = 0; p < n; ++p)
    line[p] = best[std::size_t(p)] > cut ? kFar : best[std::size_t(p)];
}

// Along Cb: the `lines` rows of a Y plane, each `n` contiguous Cr values, in place.
void chromaAcross(float* plane, int lines, int n, int window, float cut) {
  const std::size_t cells = std::size_t(lines) * std::size_t(n);
  if (std::all_of(plane, plane + cells, [](float v) { return v >= kFar; })) return;
  window = std::min(window, lines - 1);
  std::array<float, kTableSide * kTableSide> in, best;
  std::copy(plane, plane + cells, in.begin());
  std::fill(best.begin(), best.begin() + std::ptrdiff_t(cells), kFar);
  for (int p = 0; p < lines; ++p) {
    float* out = &best[std::size_t(p) * std::size_t(n)];
    for (int q = std::max(0, p - window); q <= std::min(lines - 1, p + window); ++q) {
      const float* from = &in[std::size_t(q) * std::size_t(n)];
      const float add = float((p - q) * (p - q));
      for (int j = 0; j < n; ++j)
        out[j] = std::min(out[j], from[j] + add);
    }
  }
  for (std::size_t i = 0; i < cells; ++i)
    plane[i] = best[i] > cut ? kFar : best[i];
}

// The cells a class's distances matter in: its samples' cells and what lies within the
// reach around them (farther cells can neither take the class nor join a set with it).
struct Box {
  int lo[3] = {kTableSide, kTableSide, kTableSide}, hi[3] = {-1, -1, -1};  // Y, Cb, Cr
  void add(CellCoord c) {
    const int v[3] = {c.y, c.cb, c.cr};
    for (int a = 0; a < 3; ++a)
      lo[a] = std::min(lo[a], v[a]), hi[a] = std::max(hi[a], v[a]);
  }
  void grow(int y, int chroma) {
    const int by[3] = {y, chroma, chroma};
    for (int a = 0; a < 3; ++a)
      lo[a] = std::max(0, lo[a] - by[a]), hi[a] = std::min(kTableSide - 1, hi[a] + by[a]);
  }
};

// A class's squared weighted distances over its box, seeds 0 and the rest kFar at first,
// then transformed axis by axis: Cr, Cb (weight 1), then Y (weight W^2).
struct ClassField {
  Box box;
  int ny = 0, ncb = 0, ncr = 0;
  std::vector<float> d;
  std::size_t index(int y, int cb, int cr) const {
    return (std::size_t(y - box.lo[0]) * std::size_t(ncb) + std::size_t(cb - box.lo[1])) *
               std::size_t(ncr) +
           std::size_t(cr - box.lo[2]);
  }
  void allocate() {
    ny = box.hi[0] - box.lo[0] + 1, ncb = box.hi[1] - box.lo[1] + 1,
    ncr = box.hi[2] - box.lo[2] + 1;
    d.assign(std::size_t(ny) * std::size_t(ncb) * std::size_t(ncr), kFar);
  }
  // Y first, while the seeds are sparse (the envelope's cost grows with them), then
  // the chroma axes, whose weight is 1 and whose reach is short, by brute force.
  void transform(float yWeight, float cut) {
    const std::size_t plane = std::size_t(ncb) * std::size_t(ncr);
    transformAcross(d.data(), ny, plane, plane, yWeight * yWeight, cut);
    const int window = int(std::sqrt(cut)) + 1;
    for (int y = 0; y < ny; ++y) {
      float* at = &d[std::size_t(y) * plane];
      for (int cb = 0; cb < ncb; ++cb)
        chromaLine(at + std::size_t(cb) * std::size_t(ncr), ncr, window, cut);
      chromaAcross(at, ncb, ncr, window, cut);
    }
  }
  // Visits every cell of the box with its distance.
  template <typename Visit>
  void forEach(Visit visit) const {
    forEachRow([&](std::uint32_t cell, const float* row, int count) {
      for (int i = 0; i < count; ++i)
        visit(cell + std::uint32_t(i), row[i]);
    });
  }
  // Visits the box a Cr row at a time: the first cell's index, the row's distances and
  // how many there are (the table's cells of a row are consecutive too).
  template <typename Visit>
  void forEachRow(Visit visit) const {
    std::size_t i = 0;
    for (int y = box.lo[0]; y <= box.hi[0]; ++y)
      for (int cb = box.lo[1]; cb <= box.hi[1]; ++cb, i += std::size_t(ncr))
        visit(cellIndex(CellCoord{y, cb, box.lo[2]}), &d[i], ncr);
  }
};

}  // namespace

Status validate(const AutocalOptions& o) {
  if (!(o.distance > 0 && o.distance <= 64))
    return Error{"--distance must be above 0 and at most 64 cells"};
  if (!(o.margin >= 0 && o.margin <= 64)) return Error{"--margin must be 0 to 64 cells"};
  if (!(o.yWeight > 0 && o.yWeight <= 64))
    return Error{"--y-weight must be above 0 and at most 64"};
  return {};
}

double cellDistance(CellCoord a, CellCoord b, double yWeight) {
  const double dy = yWeight * (a.y - b.y), dcb = a.cb - b.cb, dcr = a.cr - b.cr;
  return std::sqrt(dy * dy + dcb * dcb + dcr * dcr);
}

namespace {

// One field per class and one, the last, for the none samples.
constexpr int kSlots = kMaxClasses + 1;
int slotOf(int classBit) {
  return classBit == kNoClass ? kMaxClasses : classBit;
}
bool usable(const ColourSample& s) {
  return s.classBit >= kNoClass && s.classBit < kMaxClasses;
}
CellCoord cellOf(const ColourSample& s) {
  return cellCoord(cellIndex(s.colour.y, s.colour.cb, s.colour.cr));
}

struct SlotFields {
  std::array<ClassField, kSlots> field;
  std::array<bool, kSlots> taught{};

  // The squared distance of `cell` to the slot's samples; kFar beyond its reach.
  float at(int slot, CellCoord cell) const {
    const ClassField& f = field[std::size_t(slot)];
    if (!taught[std::size_t(slot)] || cell.y < f.box.lo[0] || cell.y > f.box.hi[0] ||
        cell.cb < f.box.lo[1] || cell.cb > f.box.hi[1] || cell.cr < f.box.lo[2] ||
        cell.cr > f.box.hi[2])
      return kFar;
    return f.d[f.index(cell.y, cell.cb, cell.cr)];
  }
};

// Each class's distances only within the reach of its samples: beyond it a cell can
// neither take the class nor join a set with it.
void buildFields(const std::vector<ColourSample>& samples, const AutocalOptions& options,
                 SlotFields& out) {
  for (const ColourSample& s : samples)
    if (usable(s)) {
      out.taught[std::size_t(slotOf(s.classBit))] = true;
      out.field[std::size_t(slotOf(s.classBit))].box.add(cellOf(s));
    }
  const double reach = options.distance + options.margin;
  // decideCell compares squared distances with at most reach^2 + 1e-6: far above the
  // rounding of these sums, so nothing it could take is cut.
  const float cut = float(reach * reach + 1e-3);
  for (int c = 0; c < kSlots; ++c)
    if (out.taught[std::size_t(c)]) {
      out.field[std::size_t(c)].box.grow(int(std::ceil(reach / options.yWeight)),
                                         int(std::ceil(reach)));
      out.field[std::size_t(c)].allocate();
    }
  for (const ColourSample& s : samples)
    if (usable(s)) {
      const CellCoord at = cellOf(s);
      ClassField& f = out.field[std::size_t(slotOf(s.classBit))];
      f.d[f.index(at.y, at.cb, at.cr)] = 0;
    }
  for (int c = 0; c < kSlots; ++c)
    if (out.taught[std::size_t(c)])
      out.field[std::size_t(c)].transform(float(options.yWeight), cut);
}

// A cell's classes from its squared distance to the nearest sample of any slot and to
// each class's: compared as squared distances, d <= D is d^2 <= D^2 and
// d_c <= d + M is d_c^2 <= (d + M)^2.
template <typename DistanceOf>
ClassBits decideCell(float nearest, const std::array<bool, kSlots>& taught, DistanceOf distanceOf,
                     const AutocalOptions& options) {
  const double best = nearest;
  if (best > options.distance * options.distance + 1e-6) return 0;
  const double within = std::sqrt(best) + options.margin;
  ClassBits bits = 0;
  for (int c = 0; c < kMaxClasses; ++c)
    if (taught[std::size_t(c)] && distanceOf(c) <= within * within + 1e-6)
      bits = static_cast<ClassBits>(bits | (1u << c));
  return bits;
}

}  // namespace

struct Autocalibration::Fields {
  AutocalOptions options;
  SlotFields slots;
  std::vector<float> nearest;  // per cell, over every slot
};

Autocalibration::Autocalibration() : Autocalibration({}, AutocalOptions{}) {}
Autocalibration::~Autocalibration() = default;
Autocalibration::Autocalibration(Autocalibration&&) noexcept = default;
Autocalibration& Autocalibration::operator=(Autocalibration&&) noexcept = default;

Autocalibration::Autocalibration(const std::vector<ColourSample>& samples,
                                 const AutocalOptions& options)
    : fields_(std::make_unique<Fields>()) {
  Fields& f = *fields_;
  f.options = options;
  buildFields(samples, options, f.slots);
  f.nearest.assign(std::size_t(kTableCells), kFar);
  for (int c = 0; c < kSlots; ++c)
    if (f.slots.taught[std::size_t(c)])
      f.slots.field[std::size_t(c)].forEachRow([&](std::uint32_t cell, const float* d, int count) {
        float* nearest = &f.nearest[cell];
        for (int i = 0; i < count; ++i)
          nearest[i] = std::min(nearest[i], d[i]);
      });
  // decideCell for every cell at once, a class's box at a time: a cell near enough to
  // a sample takes each class whose distance is within the margin of the nearest.
  // The bound is the same double decideCell compares with, so the cells are its.
  std::vector<double> within(std::size_t(kTableCells), -1.0);  // -1: too far from all
  const double reach = options.distance * options.distance + 1e-6;
  for (std::size_t cell = 0; cell < within.size(); ++cell) {
    const double best = f.nearest[cell];
    if (best > reach) continue;
    const double bound = std::sqrt(best) + options.margin;
    within[cell] = bound * bound + 1e-6;
  }
  std::vector<ClassBits> cells(std::size_t(kTableCells), 0);
  for (int c = 0; c < kMaxClasses; ++c) {
    if (!f.slots.taught[std::size_t(c)]) continue;
    const auto bit = static_cast<ClassBits>(1u << c);
    f.slots.field[std::size_t(c)].forEachRow([&](std::uint32_t cell, const float* d, int count) {
      const double* bound = &within[cell];
      ClassBits* out = &cells[cell];
      for (int i = 0; i < count; ++i)
        out[i] = static_cast<ClassBits>(out[i] | (double(d[i]) <= bound[i] ? bit : 0));
    });
  }
  table_ = ColorTable(std::move(cells));
}

ChangeList Autocalibration::changesWith(const std::vector<ColourSample>& extra) const {
  if (!fields_) return {};  // moved from
  const Fields& f = *fields_;
  SlotFields added;
  buildFields(extra, f.options, added);
  // Only cells within reach of the extra samples can change.
  std::vector<std::uint32_t> region;
  for (int c = 0; c < kSlots; ++c)
    if (added.taught[std::size_t(c)])
      added.field[std::size_t(c)].forEach(
          [&](std::uint32_t cell, float) { region.push_back(cell); });
  std::sort(region.begin(), region.end());
  region.erase(std::unique(region.begin(), region.end()), region.end());
  std::array<bool, kSlots> taught = f.slots.taught;
  for (int c = 0; c < kSlots; ++c)
    taught[std::size_t(c)] = taught[std::size_t(c)] || added.taught[std::size_t(c)];
  ChangeList changes;
  for (std::uint32_t cell : region) {
    const CellCoord at = cellCoord(cell);
    // A minimum over the union of seeds is the minimum of the two fields' minima
    // (rounding is monotonic), so this is the field a rebuild would compute.
    auto distanceOf = [&](int k) { return std::min(f.slots.at(k, at), added.at(k, at)); };
    float nearest = f.nearest[cell];
    for (int c = 0; c < kSlots; ++c)
      if (added.taught[std::size_t(c)]) nearest = std::min(nearest, added.at(c, at));
    const ClassBits after = decideCell(nearest, taught, distanceOf, f.options);
    const ClassBits before = table_.cell(cell);
    if (after != before) changes.push_back({cell, before, after});
  }
  return changes;
}

ColorTable autocalibrate(const std::vector<ColourSample>& samples, const AutocalOptions& options) {
  return Autocalibration(samples, options).table();
}

std::vector<TeachQuality> teachQualities(const std::vector<ColourSample>& samples,
                                         const ColorTable& table) {
  std::array<int, kMaxClasses> count{}, alone{};
  std::array<std::array<int, kMaxClasses>, kMaxClasses> with{};
  for (const ColourSample& s : samples) {
    if (s.classBit < 0 || s.classBit >= kMaxClasses) continue;
    const auto c = std::size_t(s.classBit);
    ++count[c];
    const ClassBits cell = table.classify(s.colour.y, s.colour.cb, s.colour.cr);
    if (cell == ClassBits(1u << c)) {
      ++alone[c];
      continue;
    }
    for (int o = 0; o < kMaxClasses; ++o)
      if (o != s.classBit && (cell & (1u << o))) ++with[c][std::size_t(o)];
  }
  std::vector<TeachQuality> out;
  for (int c = 0; c < kMaxClasses; ++c) {
    if (!count[std::size_t(c)]) continue;
    TeachQuality q;
    q.classBit = c;
    q.samples = count[std::size_t(c)];
    q.quality =
        static_cast<int>(std::lround(100.0 * alone[std::size_t(c)] / count[std::size_t(c)]));
    const auto& row = with[std::size_t(c)];
    const auto most = std::max_element(row.begin(), row.end());
    if (*most > 0) q.collidesWith = static_cast<int>(most - row.begin());
    out.push_back(q);
  }
  return out;
}

std::string describeTeachQualities(const std::vector<TeachQuality>& qualities,
                                   const ClassSet& classes) {
  std::string text;
  for (const TeachQuality& q : qualities) {
    text += (text.empty() ? "" : ", ") + classes.describe(ClassBits(1u << q.classBit)) + " " +
            std::to_string(q.quality);
    if (q.collidesWith >= 0)
      text += " (collides with " + classes.describe(ClassBits(1u << q.collidesWith)) + ")";
  }
  return text;
}

std::vector<ColourSample> samplesUnderLighting(const std::vector<ColourSample>& samples,
                                               const std::vector<Lighting>& steps) {
  std::vector<ColourSample> out;
  out.reserve(samples.size() * steps.size());
  for (const Lighting& lighting : steps) {
    if (lighting.original()) {
      out.insert(out.end(), samples.begin(), samples.end());
      continue;
    }
    Lighting uniform = lighting;
    uniform.gradient = 0;  // a sample has no place in the frame
    for (const ColourSample& s : samples) {
      const std::uint8_t pixel[3] = {s.colour.y, s.colour.cb, s.colour.cr};
      const auto relit = relightFrame({PixelFormat::Ycbcr444, pixel, 1, 1, 3}, uniform);
      out.push_back({Ycbcr{relit[0], relit[1], relit[2]}, s.classBit});
    }
  }
  return out;
}

}  // namespace ctab
