#include <algorithm>
#include <chrono>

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

// kSingleBit[v] = i when v is exactly {class i}, else -1.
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

std::uint32_t findRoot(std::vector<std::uint32_t>& parent, std::uint32_t x) {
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
void unite(std::vector<std::uint32_t>& parent, std::uint32_t a, std::uint32_t b) {
  const std::uint32_t ra = findRoot(parent, a), rb = findRoot(parent, b);
  if (ra < rb)
    parent[rb] = ra;
  else if (rb < ra)
    parent[ra] = rb;
}

// Calls f(i, j) for every run i of the row above and run j of the row below that
// touch: share a column (reach 0) or a corner too (reach 1, 8-connectivity).
template <typename F>
void forEachTouchingPair(const Run* runs, std::size_t aBegin, std::size_t aEnd, std::size_t bBegin,
                         std::size_t bEnd, int reach, F&& f) {
  std::size_t i = aBegin;
  for (std::size_t j = bBegin; j < bEnd; ++j) {
    const Run& b = runs[j];
    // Runs above that end left of b end left of every later b too.
    while (i < aEnd && runs[i].x1 + reach <= b.x0)
      ++i;
    for (std::size_t k = i; k < aEnd && runs[k].x0 < b.x1 + reach; ++k)
      f(k, j);
  }
}

template <typename T>
void growTo(std::vector<T>& v, std::size_t n) {
  if (v.size() < n) v.resize(n);
}

void encodeImageRuns(const ClassImage& classes, const detail::RowKernels& kernels,
                     std::vector<std::uint16_t>& scratch, RunList& out) {
  const int w = classes.width, h = classes.height;
  out.runs.resize(static_cast<std::size_t>(w) * h);
  out.rowStart.resize(static_cast<std::size_t>(h) + 1);
  growTo(scratch, detail::encodeScratchSize(w));
  std::uint32_t n = 0;
  for (int y = 0; y < h; ++y) {
    out.rowStart[static_cast<std::size_t>(y)] = n;
    n += kernels.encodeRuns(&classes.pixels[static_cast<std::size_t>(y) * w], w,
                            static_cast<std::uint16_t>(y), out.runs.data() + n, scratch.data());
  }
  out.rowStart[static_cast<std::size_t>(h)] = n;
  out.runs.resize(n);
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

std::string kernelName(KernelChoice kernels) {
  return detail::kernelsFor(kernels).name;
}

void renderRuns(const RunList& runs, int width, int height, ClassImage& out) {
  out.width = width;
  out.height = height;
  out.pixels.assign(static_cast<std::size_t>(width) * height, 0);
  for (const Run& r : runs.runs)
    std::fill_n(&out.pixels[static_cast<std::size_t>(r.y) * width + r.x0], r.length(), r.cls);
}

void classifyImage(const ImageView& image, const ColorTable& table, ClassImage& out,
                   KernelChoice kernels) {
  const auto classify = detail::kernelsFor(kernels).classifyFor(image.format);
  out.width = image.width;
  out.height = image.height;
  out.pixels.resize(static_cast<std::size_t>(image.width) * image.height);
  for (int y = 0; y < image.height; ++y)
    classify(image.row(y), table.data(), &out.pixels[static_cast<std::size_t>(y) * image.width],
             image.width);
}

Segmenter::Segmenter(SegmenterOptions options) : options_(options) {
  if (!validate(options_)) options_ = SegmenterOptions{};
}

Status Segmenter::setOptions(const SegmenterOptions& options) {
  Status valid = validate(options);
  if (valid) options_ = options;
  return valid;
}

Status Segmenter::segment(const ImageView& image, const ColorTable& table, Segmentation& seg) {
  if (Status valid = validate(image); !valid) return valid;
  auto t = Clock::now();
  const detail::RowKernels& kernels = detail::kernelsFor(options_.kernels);
  const int w = image.width, h = image.height;
  seg.width = w;
  seg.height = h;
  seg.timings = StageTimings{};

  // Pass 1: classify each row, then run-length encode it while it is in the cache.
  const auto classify = kernels.classifyFor(image.format);
  ClassImage& raw = seg.rawClasses;
  raw.width = w;
  raw.height = h;
  raw.pixels.resize(static_cast<std::size_t>(w) * h);
  RunList& rawRuns = seg.rawRuns;
  rawRuns.runs.resize(static_cast<std::size_t>(w) * h);
  rawRuns.rowStart.resize(static_cast<std::size_t>(h) + 1);
  growTo(encodeScratch_, detail::encodeScratchSize(w));
  std::uint32_t n = 0;
  for (int y = 0; y < h; ++y) {
    ClassBits* row = &raw.pixels[static_cast<std::size_t>(y) * w];
    classify(image.row(y), table.data(), row, w);
    rawRuns.rowStart[static_cast<std::size_t>(y)] = n;
    n += kernels.encodeRuns(row, w, static_cast<std::uint16_t>(y), rawRuns.runs.data() + n,
                            encodeScratch_.data());
  }
  rawRuns.rowStart[static_cast<std::size_t>(h)] = n;
  rawRuns.runs.resize(n);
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
      seg.runs = seg.rawRuns;
      break;
    case SegmentationMode::ModeFilter:
      applyModeFilter(seg);
      seg.timings.resolve = lap(t);
      break;
  }
  collectBlobs(seg, t);
  return {};
}

// Pass 2: runs of equal ambiguous class that share a column form a region.
void Segmenter::groupAmbiguousRuns(const Segmentation& seg) {
  const RunList& rr = seg.rawRuns;
  const Run* runs = rr.runs.data();
  const std::size_t n = rr.runs.size();
  growTo(parent_, n);
  for (std::uint32_t i = 0; i < n; ++i)
    parent_[i] = i;
  for (int y = 1; y < seg.height; ++y)
    forEachTouchingPair(runs, rr.rowBegin(y - 1), rr.rowEnd(y - 1), rr.rowBegin(y), rr.rowEnd(y), 0,
                        [&](std::size_t a, std::size_t b) {
                          if (runs[a].cls == runs[b].cls && isAmbiguous(runs[a].cls))
                            unite(parent_, static_cast<std::uint32_t>(a),
                                  static_cast<std::uint32_t>(b));
                        });
  // Number the regions in the order of their roots (their first runs).
  growTo(regionOf_, n);
  regionClass_.clear();
  for (std::uint32_t i = 0; i < n; ++i) {
    if (!isAmbiguous(runs[i].cls)) continue;
    const std::uint32_t root = findRoot(parent_, i);
    if (root == i) {
      regionOf_[i] = static_cast<std::uint32_t>(regionClass_.size());
      regionClass_.push_back(runs[i].cls);
    } else {
      regionOf_[i] = regionOf_[root];
    }
  }
}

// Pass 3: every 4-neighbour pair (pixel of a region, pixel of exactly one member
// class) is one vote, counted per edge.
void Segmenter::collectVotes(const Segmentation& seg) {
  const RunList& rr = seg.rawRuns;
  const Run* runs = rr.runs.data();
  votes_.assign(regionClass_.size(), {});
  auto vote = [&](std::size_t region, ClassBits regionClass, ClassBits neighbour, int count) {
    const int bit = kSingleBit.index[neighbour];
    if (bit >= 0 && (regionClass & neighbour))
      votes_[region][static_cast<std::size_t>(bit)] += static_cast<std::uint32_t>(count);
  };
  for (int y = 0; y < seg.height; ++y) {
    const std::size_t begin = rr.rowBegin(y), end = rr.rowEnd(y);
    for (std::size_t i = begin; i < end; ++i) {  // left and right in the same row
      const Run& r = runs[i];
      if (!isAmbiguous(r.cls)) continue;
      if (i > begin && runs[i - 1].x1 == r.x0) vote(regionOf_[i], r.cls, runs[i - 1].cls, 1);
      if (i + 1 < end && runs[i + 1].x0 == r.x1) vote(regionOf_[i], r.cls, runs[i + 1].cls, 1);
    }
    if (y == 0) continue;
    forEachTouchingPair(runs, rr.rowBegin(y - 1), rr.rowEnd(y - 1), begin, end, 0,
                        [&](std::size_t a, std::size_t b) {  // above and below
                          const Run &ra = runs[a], &rb = runs[b];
                          if (ra.cls == rb.cls) return;
                          const int overlap = std::min(ra.x1, rb.x1) - std::max(ra.x0, rb.x0);
                          if (isAmbiguous(rb.cls)) vote(regionOf_[b], rb.cls, ra.cls, overlap);
                          if (isAmbiguous(ra.cls)) vote(regionOf_[a], ra.cls, rb.cls, overlap);
                        });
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
  out.runs.resize(rr.runs.size());
  out.rowStart.resize(static_cast<std::size_t>(seg.height) + 1);
  std::size_t n = 0;
  for (int y = 0; y < seg.height; ++y) {
    const std::size_t rowBegin = n;
    out.rowStart[static_cast<std::size_t>(y)] = static_cast<std::uint32_t>(n);
    for (std::size_t i = rr.rowBegin(y); i < rr.rowEnd(y); ++i) {
      Run r = rr.runs[i];
      if (isAmbiguous(r.cls)) r.cls = resolved_[regionOf_[i]];
      if (r.cls == 0) continue;
      if (n > rowBegin && out.runs[n - 1].x1 == r.x0 && out.runs[n - 1].cls == r.cls)
        out.runs[n - 1].x1 = r.x1;
      else
        out.runs[n++] = r;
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
  filtered_ = raw;
  const int w = seg.width, h = seg.height;
  for (const Run& r : seg.rawRuns.runs) {
    if (!isAmbiguous(r.cls)) continue;
    for (int x = r.x0; x < r.x1; ++x) {
      std::uint32_t counts[kMaxClasses] = {};
      for (int dy = -1; dy <= 1; ++dy) {
        const int yy = r.y + dy;
        if (yy < 0 || yy >= h) continue;
        for (int dx = -1; dx <= 1; ++dx) {
          const int xx = x + dx;
          if (xx < 0 || xx >= w) continue;
          const ClassBits q = raw.at(xx, yy);
          const int bit = kSingleBit.index[q];
          if (bit >= 0 && (q & r.cls)) ++counts[bit];
        }
      }
      int best = 0;
      for (int c = 1; c < kMaxClasses; ++c)
        if (counts[c] > counts[best]) best = c;
      filtered_.at(x, r.y) = counts[best] > 0 ? static_cast<ClassBits>(1u << best) : ClassBits{0};
    }
  }
  encodeImageRuns(filtered_, detail::kernelsFor(options_.kernels), encodeScratch_, seg.runs);
}

// Pass 5b and 6: final regions of equal class, then one blob per region.
void Segmenter::collectBlobs(Segmentation& seg, std::chrono::steady_clock::time_point& t) {
  const RunList& fr = seg.runs;
  const Run* runs = fr.runs.data();
  const std::size_t n = fr.runs.size();
  const int reach = options_.connectivity == 8 ? 1 : 0;
  growTo(parent_, n);
  for (std::uint32_t i = 0; i < n; ++i)
    parent_[i] = i;
  for (int y = 1; y < seg.height; ++y)
    forEachTouchingPair(runs, fr.rowBegin(y - 1), fr.rowEnd(y - 1), fr.rowBegin(y), fr.rowEnd(y),
                        reach, [&](std::size_t a, std::size_t b) {
                          if (runs[a].cls == runs[b].cls)
                            unite(parent_, static_cast<std::uint32_t>(a),
                                  static_cast<std::uint32_t>(b));
                        });
  seg.timings.merge = lap(t);

  seg.blobs.clear();
  blobSums_.clear();
  growTo(blobOf_, n);
  for (std::uint32_t i = 0; i < n; ++i) {
    const Run& r = runs[i];
    const std::uint32_t root = findRoot(parent_, i);
    if (root == i) {  // roots come first: a region's root is its first run
      blobOf_[i] = static_cast<std::uint32_t>(seg.blobs.size());
      Blob b;
      b.cls = r.cls;
      b.x0 = r.x0;
      b.x1 = r.x1 - 1;
      b.y0 = b.y1 = r.y;
      seg.blobs.push_back(b);
      blobSums_.push_back(0);
      blobSums_.push_back(0);
    } else {
      blobOf_[i] = blobOf_[root];
    }
    const std::uint32_t id = blobOf_[i];
    Blob& b = seg.blobs[id];
    const std::int64_t len = r.length();
    b.area += static_cast<std::uint32_t>(len);
    b.runs += 1;
    b.x0 = std::min<int>(b.x0, r.x0);
    b.x1 = std::max<int>(b.x1, r.x1 - 1);
    b.y1 = r.y;                                                               // rows come in order
    blobSums_[2 * id] += (static_cast<std::int64_t>(r.x0) + r.x1 - 1) * len;  // twice the sum of x
    blobSums_[2 * id + 1] += static_cast<std::int64_t>(r.y) * len;
  }
  std::size_t kept = 0;
  for (std::size_t id = 0; id < seg.blobs.size(); ++id) {
    Blob b = seg.blobs[id];
    if (b.area < static_cast<std::uint32_t>(options_.minArea)) continue;
    b.cx = static_cast<double>(blobSums_[2 * id]) / (2.0 * b.area);
    b.cy = static_cast<double>(blobSums_[2 * id + 1]) / b.area;
    seg.blobs[kept++] = b;
  }
  seg.blobs.resize(kept);
  seg.timings.blobs = lap(t);
}

}  // namespace ctab
