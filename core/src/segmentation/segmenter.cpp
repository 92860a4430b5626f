#include <algorithm>
#include <chrono>
#include <cstring>

#include "ctab/segmentation.h"

#include "row_kernels.h"

namespace ctab {
namespace {

using Clock = std::chrono::steady_clock;

// Milliseconds since t, and t moved to now: one call per finished stage.
double lap(Clock::time_point& t) {
  const auto now = Clock::now();
  const double ms = std::chrono::duration<double, std::milli>(now - t).count();
  t = now;
  return ms;
}

// kSingleBit.index[v] = i when v is exactly {class i}, else -1.
struct SingleBitTable {
  std::int8_t index[256];
  constexpr SingleBitTable() : index() {
    for (int v = 0; v < 256; ++v)
      index[v] = -1;
    for (int i = 0; i < 8; ++i)
      index[1 << i] = static_cast<std::int8_t>(i);
  }
};
constexpr SingleBitTable kSingleBit;

std::uint32_t findRoot(std::uint32_t* parent, std::uint32_t x) {
  std::uint32_t root = x;
  while (parent[root] != root)
    root = parent[root];
  while (parent[x] != root) {  // path compression
    const std::uint32_t next = parent[x];
    parent[x] = root;
    x = next;
  }
  return root;
}

// The smaller index becomes the root, so a region's root is its first run.
void unite(std::uint32_t* parent, std::uint32_t a, std::uint32_t b) {
  const std::uint32_t ra = findRoot(parent, a), rb = findRoot(parent, b);
  if (ra < rb)
    parent[rb] = ra;
  else if (rb < ra)
    parent[ra] = rb;
}

// Calls f(i, j) for every element i of the row above [aBegin, aEnd) and j of the row
// below [bBegin, bEnd) whose runs touch: share a column (reach 0) or also a corner
// (reach 1, 8-connectivity). runAt maps an element to its run; both rows ascend in x.
template <typename RunAt, typename F>
void forEachTouchingPair(std::size_t aBegin, std::size_t aEnd, std::size_t bBegin, std::size_t bEnd,
                         int reach, RunAt&& runAt, F&& f) {
  std::size_t i = aBegin;
  for (std::size_t j = bBegin; j < bEnd && i < aEnd; ++j) {
    const Run& b = runAt(j);
    // Runs above that end left of b end left of every later b too.
    while (i < aEnd && runAt(i).x1 + reach <= b.x0)
      ++i;
    for (std::size_t k = i; k < aEnd && runAt(k).x0 < b.x1 + reach; ++k)
      f(k, j);
  }
}

template <typename T, typename A>
void growTo(std::vector<T, A>& v, std::size_t n) {
  if (v.size() < n) v.resize(n);
}

// A plain memcpy: vector assignment constructs elements one by one through the
// uninitialising allocator.
void copyRuns(const RunList& from, RunList& to) {
  to.runs.resize(from.runs.size());
  if (!from.runs.empty())
    std::memcpy(to.runs.data(), from.runs.data(), from.runs.size() * sizeof(Run));
  to.rowStart.assign(from.rowStart.begin(), from.rowStart.end());
}

struct LabelTally {
  std::uint32_t labels = 0;
  bool united = false;  // whether any two labels met
};

// The labelling sweep, with the connectivity's reach (0 or 1) known at compile time
// and all state in locals: in the member version the compiler spilled half of it.
using detail::LabelledRun;

template <int Reach, typename Stats>
LabelTally labelRuns(const RunList& fr, int height, LabelledRun* rows, std::size_t rowCapacity,
                     std::uint32_t* parent, Stats* stats) {
  constexpr std::uint32_t kNoLabel = ~0u;
  constexpr std::int32_t kBeyond = 1 << 20;
  const Run* runs = fr.runs.data();
  const std::uint32_t* rowStart = fr.rowStart.data();
  LabelledRun* above = rows;  // the previous row's runs, then a sentinel
  LabelledRun* current = rows + rowCapacity;
  above[0] = {kBeyond, kBeyond, 0, 0};
  std::uint32_t labels = 0;
  bool united = false;
  for (int y = 0; y < height; ++y) {
    const LabelledRun* a = above;
    LabelledRun* out = current;
    const std::size_t end = rowStart[y + 1];
    for (std::size_t j = rowStart[y]; j < end; ++j) {
      const Run r = runs[j];
      std::uint32_t label = kNoLabel;
      while (a->x1 + Reach <= r.x0)
        ++a;
      for (const LabelledRun* k = a; k->x0 < r.x1 + Reach; ++k) {
        if (k->cls != r.cls) continue;
        if (label == kNoLabel) {
          label = k->label;
        } else if (k->label != label) {
          unite(parent, label, k->label);
          united = true;
        }
      }
      const std::int64_t length = r.x1 - r.x0;
      const std::int64_t twiceSumX = (static_cast<std::int64_t>(r.x0) + r.x1 - 1) * length;
      if (label == kNoLabel) {
        label = labels++;
        parent[label] = label;
        Stats& s = stats[label];
        s.area = static_cast<std::uint32_t>(length);
        s.runs = 1;
        s.x0 = r.x0;
        s.x1 = r.x1 - 1;
        s.y0 = s.y1 = r.y;
        s.twiceSumX = twiceSumX;
        s.sumY = r.y * length;
        s.cls = r.cls;
      } else {
        Stats& s = stats[label];
        s.area += static_cast<std::uint32_t>(length);
        s.runs += 1;
        s.x0 = std::min<int>(s.x0, r.x0);
        s.x1 = std::max<int>(s.x1, r.x1 - 1);
        s.y1 = r.y;  // rows come in order; y0 is the label's first row
        s.twiceSumX += twiceSumX;
        s.sumY += r.y * length;
      }
      *out++ = {r.x0, r.x1, label, r.cls};
    }
    *out = {kBeyond, kBeyond, 0, 0};
    std::swap(above, current);
  }
  LabelTally tally;
  tally.labels = labels;
  tally.united = united;
  return tally;
}

}  // namespace

const char* modeName(SegmentationMode mode) {
  switch (mode) {
    case SegmentationMode::Ambiguous:
      return "ambiguous";
    case SegmentationMode::Plain:
      return "plain";
    case SegmentationMode::ModeFilter:
      return "modefilter";
  }
  return "?";
}

const std::array<const char*, StageTimings::kStages>& StageTimings::names() {
  static const std::array<const char*, kStages> n{"classify", "group", "vote",
                                                  "resolve",  "merge", "blobs"};
  return n;
}

Status validate(const SegmenterOptions& options) {
  if (options.threshold < 0) return Error{"threshold must be 0 or more"};
  if (options.connectivity != 4 && options.connectivity != 8)
    return Error{"connectivity must be 4 or 8, not " + std::to_string(options.connectivity)};
  if (options.minArea < 1) return Error{"minimum blob area must be 1 or more"};
  return {};
}

void renderRuns(const RunList& runs, int width, int height, ClassImage& out) {
  out.width = width;
  out.height = height;
  out.pixels.assign(static_cast<std::size_t>(width) * height, 0);
  for (const Run& r : runs.runs)
    std::fill_n(&out.pixels[static_cast<std::size_t>(r.y) * width + r.x0], r.length(), r.cls);
}

Segmenter::Segmenter(SegmenterOptions options)
    : options_(validate(options) ? options : SegmenterOptions{}), classifier_(options_.kernels) {}

Status Segmenter::setOptions(const SegmenterOptions& options) {
  Status valid = validate(options);
  if (!valid) return valid;
  if (options.kernels != options_.kernels) classifier_ = PixelClassifier(options.kernels);
  options_ = options;
  return valid;
}

Status Segmenter::segment(const ImageView& image, const ColorTable& table, Segmentation& seg) {
  if (Status valid = validate(image); !valid) return valid;
  auto t = Clock::now();
  seg.width = image.width;
  seg.height = image.height;
  seg.timings = StageTimings{};
  encodeRows(image, table, seg);
  seg.timings.classify = lap(t);
  switch (options_.mode) {
    case SegmentationMode::Ambiguous:
      groupAmbiguousRuns(seg);
      seg.timings.group = lap(t);
      collectVotes(seg);
      seg.timings.vote = lap(t);
      resolveRegions();
      seg.timings.resolve = lap(t);
      mergeResolvedRuns(seg);
      break;
    case SegmentationMode::Plain:
      copyRuns(seg.rawRuns, seg.runs);
      break;
    case SegmentationMode::ModeFilter:
      applyModeFilter(seg);
      seg.timings.resolve = lap(t);
      break;
  }
  labelFinalRegions(seg);
  seg.timings.merge = lap(t);
  collectBlobs(seg);
  seg.timings.blobs = lap(t);
  return {};
}

// Pass 1: classify each row, run-length encode it while it is in the cache, and note
// which runs are ambiguous (the only ones passes 2 to 4 look at).
void Segmenter::encodeRows(const ImageView& image, const ColorTable& table, Segmentation& seg) {
  const detail::RowKernels& kernels = classifier_.kernels();
  const auto classify = kernels.classifyFor(image.format);
  const ClassBits* lut = classifier_.prepare(table);
  const int w = image.width, h = image.height;
  const std::size_t pixels = static_cast<std::size_t>(w) * h;
  ClassImage& raw = seg.rawClasses;
  raw.width = w;
  raw.height = h;
  raw.pixels.resize(pixels);
  RunList& rr = seg.rawRuns;
  rr.runs.resize(pixels);  // at most one run per pixel; left uninitialised
  rr.rowStart.resize(static_cast<std::size_t>(h) + 1);
  growTo(encodeScratch_, detail::encodeScratchSize(w));
  growTo(ambiguousRuns_, pixels);
  ambiguousRowStart_.resize(static_cast<std::size_t>(h) + 1);
  std::uint32_t n = 0, m = 0;
  Run* runs = rr.runs.data();
  // Plain regions keep ambiguous runs as they are: only the other modes need the
  // list, and only when the table has ambiguous cells at all.
  const bool listAmbiguous =
      options_.mode != SegmentationMode::Plain && classifier_.hasAmbiguousCells(table);
  std::uint32_t* ambiguous = ambiguousRuns_.data();
  for (int y = 0; y < h; ++y) {
    ClassBits* row = &raw.pixels[static_cast<std::size_t>(y) * w];
    classify(image.row(y), lut, row, w);
    rr.rowStart[static_cast<std::size_t>(y)] = n;
    ambiguousRowStart_[static_cast<std::size_t>(y)] = m;
    const std::uint32_t end = n + kernels.encodeRuns(row, w, static_cast<std::uint16_t>(y),
                                                     runs + n, encodeScratch_.data());
    if (!listAmbiguous) {
      n = end;
      continue;
    }
    for (; n < end; ++n) {  // branch-free append
      ambiguous[m] = n;
      m += isAmbiguous(runs[n].cls);
    }
  }
  rr.rowStart[static_cast<std::size_t>(h)] = n;
  ambiguousRowStart_[static_cast<std::size_t>(h)] = m;
  rr.runs.resize(n);
}

// Pass 2: ambiguous runs of equal class that share a column form a region. The forest
// is over positions in ambiguousRuns_, which keep the runs' order.
void Segmenter::groupAmbiguousRuns(const Segmentation& seg) {
  const Run* runs = seg.rawRuns.runs.data();
  const std::uint32_t* ambiguous = ambiguousRuns_.data();
  const std::size_t m = ambiguousRowStart_[static_cast<std::size_t>(seg.height)];
  growTo(parent_, m);
  std::uint32_t* parent = parent_.data();
  for (std::uint32_t k = 0; k < m; ++k)
    parent[k] = k;
  auto runAt = [&](std::size_t k) -> const Run& { return runs[ambiguous[k]]; };
  for (int y = 1; y < seg.height; ++y) {
    const std::size_t a0 = ambiguousRowStart_[static_cast<std::size_t>(y - 1)];
    const std::size_t b0 = ambiguousRowStart_[static_cast<std::size_t>(y)];
    const std::size_t b1 = ambiguousRowStart_[static_cast<std::size_t>(y + 1)];
    forEachTouchingPair(a0, b0, b0, b1, 0, runAt, [&](std::size_t a, std::size_t b) {
      if (runAt(a).cls == runAt(b).cls)
        unite(parent, static_cast<std::uint32_t>(a), static_cast<std::uint32_t>(b));
    });
  }
  // Number the regions in the order of their roots (their first runs).
  growTo(regionOf_, m);
  regionClass_.clear();
  for (std::uint32_t k = 0; k < m; ++k) {
    const std::uint32_t root = findRoot(parent, k);
    if (root == k) {
      regionOf_[k] = static_cast<std::uint32_t>(regionClass_.size());
      regionClass_.push_back(runAt(k).cls);
    } else {
      regionOf_[k] = regionOf_[root];
    }
  }
}

// Pass 3: every 4-neighbour pair (pixel of a region, pixel of exactly one member
// class) is one vote, counted per edge: the runs beside, above and below each
// ambiguous run, by how many columns they share with it.
void Segmenter::collectVotes(const Segmentation& seg) {
  const RunList& rr = seg.rawRuns;
  const Run* runs = rr.runs.data();
  votes_.assign(regionClass_.size(), {});
  auto vote = [&](std::uint32_t region, ClassBits regionClass, ClassBits neighbour,
                  std::uint32_t count) {
    const int bit = kSingleBit.index[neighbour];
    if (bit >= 0 && (regionClass & neighbour))
      votes_[region][static_cast<std::size_t>(bit)] += count;
  };
  // Adds the votes of row `other`'s runs that share columns with r; `from` only moves
  // right, as the ambiguous runs of a row do.
  auto voteFromRow = [&](const Run& r, std::uint32_t region, std::size_t& from, std::size_t end) {
    while (from < end && runs[from].x1 <= r.x0)
      ++from;
    for (std::size_t q = from; q < end && runs[q].x0 < r.x1; ++q) {
      const int overlap = std::min(r.x1, runs[q].x1) - std::max(r.x0, runs[q].x0);
      vote(region, r.cls, runs[q].cls, static_cast<std::uint32_t>(overlap));
    }
  };
  for (int y = 0; y < seg.height; ++y) {
    const std::size_t k0 = ambiguousRowStart_[static_cast<std::size_t>(y)];
    const std::size_t k1 = ambiguousRowStart_[static_cast<std::size_t>(y + 1)];
    if (k0 == k1) continue;
    const std::size_t begin = rr.rowBegin(y), end = rr.rowEnd(y);
    std::size_t above = y > 0 ? rr.rowBegin(y - 1) : 0, aboveEnd = y > 0 ? begin : 0;
    std::size_t below = y + 1 < seg.height ? end : 0;
    const std::size_t belowEnd = y + 1 < seg.height ? rr.rowEnd(y + 1) : 0;
    for (std::size_t k = k0; k < k1; ++k) {
      const std::size_t i = ambiguousRuns_[k];
      const Run& r = runs[i];
      const std::uint32_t region = regionOf_[k];
      if (i > begin && runs[i - 1].x1 == r.x0) vote(region, r.cls, runs[i - 1].cls, 1);
      if (i + 1 < end && runs[i + 1].x0 == r.x1) vote(region, r.cls, runs[i + 1].cls, 1);
      voteFromRow(r, region, above, aboveEnd);
      voteFromRow(r, region, below, belowEnd);
    }
  }
}

// Pass 4: the best-voted member wins (lowest bit on a tie) if it beats the threshold.
void Segmenter::resolveRegions() {
  resolved_.resize(regionClass_.size());
  for (std::size_t r = 0; r < regionClass_.size(); ++r) {
    int best = -1;
    std::uint32_t bestVotes = 0;
    for (int c = 0; c < kMaxClasses; ++c) {
      if (!(regionClass_[r] & (1u << c))) continue;
      if (best < 0 || votes_[r][static_cast<std::size_t>(c)] > bestVotes) {
        best = c;
        bestVotes = votes_[r][static_cast<std::size_t>(c)];
      }
    }
    resolved_[r] = bestVotes > static_cast<std::uint32_t>(options_.threshold)
                       ? static_cast<ClassBits>(1u << best)
                       : ClassBits{0};
  }
}

// Pass 5a: the resolved runs, each row's successive runs of equal class joined.
void Segmenter::mergeResolvedRuns(Segmentation& seg) {
  const RunList& rr = seg.rawRuns;
  RunList& out = seg.runs;
  if (regionClass_.empty()) {  // nothing to resolve: the raw runs are already maximal
    copyRuns(rr, out);
    return;
  }
  out.runs.resize(rr.runs.size());
  out.rowStart.resize(static_cast<std::size_t>(seg.height) + 1);
  Run* dst = out.runs.data();
  std::size_t n = 0, k = 0;  // k walks the ambiguous runs, which come in the same order
  for (int y = 0; y < seg.height; ++y) {
    const std::size_t rowBegin = n;
    out.rowStart[static_cast<std::size_t>(y)] = static_cast<std::uint32_t>(n);
    for (std::size_t i = rr.rowBegin(y); i < rr.rowEnd(y); ++i) {
      Run r = rr.runs[i];
      if (isAmbiguous(r.cls)) r.cls = resolved_[regionOf_[k++]];
      if (r.cls == 0) continue;
      if (n > rowBegin && dst[n - 1].x1 == r.x0 && dst[n - 1].cls == r.cls)
        dst[n - 1].x1 = r.x1;
      else
        dst[n++] = r;
    }
  }
  out.rowStart[static_cast<std::size_t>(seg.height)] = static_cast<std::uint32_t>(n);
  out.runs.resize(n);
}

// Palma-Amestoy et al.'s baseline: each ambiguous pixel takes the member class most
// frequent among the unambiguous pixels of its 3x3 neighbourhood (lowest bit on a
// tie), else none; raw pixels only, in one round.
void Segmenter::applyModeFilter(Segmentation& seg) {
  const ClassImage& raw = seg.rawClasses;
  filtered_.width = raw.width;
  filtered_.height = raw.height;
  filtered_.pixels = raw.pixels;
  const int w = seg.width, h = seg.height;
  for (std::size_t k = 0; k < ambiguousRowStart_[static_cast<std::size_t>(h)]; ++k) {
    const Run& r = seg.rawRuns.runs[ambiguousRuns_[k]];
    for (int x = r.x0; x < r.x1; ++x) {
      std::uint32_t counts[kMaxClasses] = {};
      for (int yy = std::max(0, r.y - 1); yy <= std::min(h - 1, r.y + 1); ++yy)
        for (int xx = std::max(0, x - 1); xx <= std::min(w - 1, x + 1); ++xx) {
          const ClassBits q = raw.at(xx, yy);
          const int bit = kSingleBit.index[q];
          if (bit >= 0 && (q & r.cls)) ++counts[bit];
        }
      int best = 0;
      for (int c = 1; c < kMaxClasses; ++c)
        if (counts[c] > counts[best]) best = c;
      filtered_.at(x, r.y) = counts[best] > 0 ? static_cast<ClassBits>(1u << best) : ClassBits{0};
    }
  }
  const detail::RowKernels& kernels = detail::kernelsFor(options_.kernels);
  RunList& out = seg.runs;
  out.runs.resize(static_cast<std::size_t>(w) * h);
  out.rowStart.resize(static_cast<std::size_t>(h) + 1);
  std::uint32_t n = 0;
  for (int y = 0; y < h; ++y) {
    out.rowStart[static_cast<std::size_t>(y)] = n;
    n += kernels.encodeRuns(&filtered_.pixels[static_cast<std::size_t>(y) * w], w,
                            static_cast<std::uint16_t>(y), out.runs.data() + n,
                            encodeScratch_.data());
  }
  out.rowStart[static_cast<std::size_t>(h)] = n;
  out.runs.resize(n);
}

// Pass 5b: final regions in one sweep over the runs. Each run takes the label of the
// first equal run above that it touches (or a new one), labels that meet are united,
// and each label sums its runs' statistics; the smaller label stays the root, so a
// region's root label is that of its first run.
void Segmenter::labelFinalRegions(const Segmentation& seg) {
  const std::size_t n = seg.runs.runs.size();
  // Two rows of labelled runs (a row has at most width runs) and their sentinels.
  const std::size_t rowCapacity = static_cast<std::size_t>(seg.width) + 1;
  growTo(labelRows_, 2 * rowCapacity);
  growTo(labelParent_, n);
  growTo(labelStats_, n);
  LabelledRun* rows = labelRows_.data();
  const LabelTally tally = options_.connectivity == 8
                               ? labelRuns<1>(seg.runs, seg.height, rows, rowCapacity,
                                              labelParent_.data(), labelStats_.data())
                               : labelRuns<0>(seg.runs, seg.height, rows, rowCapacity,
                                              labelParent_.data(), labelStats_.data());
  labelCount_ = tally.labels;
  unitedLabels_ = tally.united;
}

// Pass 6: each label's statistics go to its root; each root is one blob.
void Segmenter::collectBlobs(Segmentation& seg) {
  std::uint32_t* parent = labelParent_.data();
  const std::uint32_t labels = labelCount_;
  // Most frames' labels never meet (U-shapes are rare): then every label is a root.
  for (std::uint32_t l = 0; unitedLabels_ && l < labels; ++l) {
    if (parent[l] == l) continue;  // a root already: most labels
    const std::uint32_t root = findRoot(parent, l);
    LabelStats& r = labelStats_[root];
    const LabelStats& s = labelStats_[l];
    r.area += s.area;
    r.runs += s.runs;
    r.x0 = std::min(r.x0, s.x0);
    r.x1 = std::max(r.x1, s.x1);
    r.y0 = std::min(r.y0, s.y0);
    r.y1 = std::max(r.y1, s.y1);
    r.twiceSumX += s.twiceSumX;
    r.sumY += s.sumY;
  }
  // Sized once and then overwritten, instead of an emplace_back (a capacity check and
  // a cleared record) per blob.
  std::vector<Blob>& blobs = seg.blobs;
  if (blobs.size() < labels) blobs.resize(labels);
  std::size_t kept = 0;
  for (std::uint32_t l = 0; l < labels; ++l) {
    const LabelStats& s = labelStats_[l];
    if (parent[l] != l || s.area < static_cast<std::uint32_t>(options_.minArea)) continue;
    Blob& b = blobs[kept++];
    b.cls = s.cls;
    b.area = s.area;
    b.x0 = s.x0;
    b.y0 = s.y0;
    b.x1 = s.x1;
    b.y1 = s.y1;
    b.cx = static_cast<double>(s.twiceSumX) / (2.0 * s.area);
    b.cy = static_cast<double>(s.sumY) / s.area;
    b.runs = s.runs;
  }
  blobs.resize(kept);
}

}  // namespace ctab
