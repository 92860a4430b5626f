// The simulated user's strokes, one class per method: ours through the core's own
// brush and first-table code, the other teams' re-implemented from their published
// behaviour as ../shared/spec/anchor-calibrators.md describes it (none of their code).
#include <algorithm>
#include <cmath>

#include "ctab/brush_sampling.h"
#include "ctab/calibration_sim.h"
#include "ctab/click_samples.h"

namespace ctab {
namespace {

// Ours: a dab as the editor's default (connected pixels within the tolerance) of radius
// R, its colours painted with colour radius C in add or replace mode.
class BrushMethod : public CalibrationMethod {
 public:
  BrushMethod(PaintOp op, SegmentationMode mode, const SimOptions& o) : op_(op), mode_(mode), o_(o) {}
  SegmentationMode mode() const override { return mode_; }
  void stroke(const ImageView& frame, int x, int y, int classBit) override {
    DabOptions dab;
    dab.radius = o_.radius;
    const PixelMask pixels = selectDab(frame, x + 0.5, y + 0.5, dab);
    if (classBit == kNoClass)  // the eraser
      table_.paint(coloursOf(frame, pixels), o_.colourRadius, PaintOp::Clear, 0);
    else
      table_.paint(coloursOf(frame, pixels), o_.colourRadius, op_, ClassBits(1u << classBit));
  }
  const ColorTable& table() const override { return table_; }

 private:
  PaintOp op_;
  SegmentationMode mode_;
  SimOptions o_;
  ColorTable table_;
};

// Ours: each stroke one click of the first table from clicks (the same dab's pixels).
class AutocalMethod : public CalibrationMethod {
 public:
  explicit AutocalMethod(const SimOptions& o) : o_(o) {}
  SegmentationMode mode() const override { return SegmentationMode::Ambiguous; }
  void stroke(const ImageView& frame, int x, int y, int classBit) override {
    DabOptions dab;
    dab.radius = o_.radius;
    const auto taken = colourSamplesOf(frame, selectDab(frame, x + 0.5, y + 0.5, dab), classBit);
    samples_.insert(samples_.end(), taken.begin(), taken.end());
    table_ = autocalibrate(samples_, o_.autocal);
  }
  const ColorTable& table() const override { return table_; }

 private:
  SimOptions o_;
  std::vector<ColourSample> samples_;
  ColorTable table_;
};

// SSL-Vision's auto colour calibration (RoboCup-SSL/ssl-vision c06bb3f, PR #138): a
// sample is one clicked pixel; every cell is scored against every sample at the colour
// of its lower corner: squared YUV distance minus a hue bonus ((1 - r) * maxDistance
// / 2 for r = angle / maxAngle < 1, else plus r * maxDistance / 2 as a penalty); the
// cell takes the class of the lowest score below maxDistance, the first listed on a
// tie; cells out of reach keep their value. A sample on the grey axis has no hue
// (their code divides by zero) and never wins. Kept incrementally: each new sample is
// scored once against every cell, and wins where it is strictly better.
class SslVisionMethod : public CalibrationMethod {
 public:
  SslVisionMethod() : best_(std::size_t(kTableCells), kMaxDistance) {}
  SegmentationMode mode() const override { return SegmentationMode::Plain; }
  void stroke(const ImageView& frame, int x, int y, int classBit) override {
    std::uint8_t p[3];
    pixelAt(frame, x, y, p);
    const double su = p[1] - 127.0, sv = p[2] - 127.0, sNorm = std::hypot(su, sv);
    if (sNorm == 0) return;
    for (std::uint32_t i = 0; i < std::uint32_t(kTableCells); ++i) {
      const CellCoord c = cellCoord(i);
      const double cy = c.y * 4, cu = c.cb * 4 - 127.0, cv = c.cr * 4 - 127.0;
      const double cNorm = std::hypot(cu, cv);
      if (cNorm == 0) continue;  // no hue: their angle is not a number, no score wins
      const double angle = std::acos(std::clamp((cu * su + cv * sv) / (cNorm * sNorm), -1.0, 1.0));
      const double r = angle / kMaxAngle;
      const double dy = cy - p[0], du = cu - su, dv = cv - sv;
      double score = dy * dy + du * du + dv * dv;
      score += r < 1 ? -(1 - r) * kMaxDistance / 2 : r * kMaxDistance / 2;
      if (score < best_[i]) {  // none: their <Clear> channel, 0
        best_[i] = score;
        (void)table_.setCell(i, classBit == kNoClass ? ClassBits(0) : ClassBits(1u << classBit));
      }
    }
  }
  const ColorTable& table() const override { return table_; }

 private:
  static constexpr double kMaxDistance = 3000, kMaxAngle = 0.3;
  std::vector<double> best_;
  ColorTable table_;
};

// rUNSWift offnao (rUNSWift-2014-release f0dc2cd): each click adds, per class, an
// ellipsoid bump exp(-q), q = (dY/a)^2 + (dU/b)^2 + (dV/b)^2, 0 for q > 1, centred on the
// clicked pixel's cell; the table is the per-cell argmax of the summed weights above
// 0.001 (ties: the lowest class), no ambiguity. Their grid is 128^3 with half-axes of
// 10 cells in Y and 20 in U and V (20 u and 40 u); on ours (4 u a cell) 5 and 10. A
// click is skipped when its cell and its 6 face neighbours already have that class.
class RunswiftMethod : public CalibrationMethod {
 public:
  SegmentationMode mode() const override { return SegmentationMode::Plain; }
  void stroke(const ImageView& frame, int x, int y, int classBit) override {
    std::uint8_t p[3];
    pixelAt(frame, x, y, p);
    const CellCoord c = cellCoord(cellIndex(p[0], p[1], p[2]));
    // None is their "background" class: its weight competes, and wins as none.
    const std::size_t slot = classBit == kNoClass ? kMaxClasses : std::size_t(classBit);
    const auto bit = classBit == kNoClass ? ClassBits(0) : ClassBits(1u << classBit);
    bool known = table_.cell(c) == bit;
    const int step[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (const auto& s : step) {
      const CellCoord n{c.y + s[0], c.cb + s[1], c.cr + s[2]};
      if (n.y < 0 || n.cb < 0 || n.cr < 0 || n.y >= kTableSide || n.cb >= kTableSide || n.cr >= kTableSide)
        continue;
      known = known && table_.cell(n) == bit;
    }
    if (known) return;
    std::vector<float>& w = weights_[slot];
    if (w.empty()) w.assign(std::size_t(kTableCells), 0.f);
    for (int dy = -kY; dy <= kY; ++dy)
      for (int du = -kUV; du <= kUV; ++du)
        for (int dv = -kUV; dv <= kUV; ++dv) {
          const CellCoord n{c.y + dy, c.cb + du, c.cr + dv};
          if (n.y < 0 || n.cb < 0 || n.cr < 0 || n.y >= kTableSide || n.cb >= kTableSide || n.cr >= kTableSide)
            continue;
          const double q = double(dy * dy) / (kY * kY) + double(du * du + dv * dv) / (kUV * kUV);
          if (q > 1) continue;
          const std::uint32_t i = cellIndex(n);
          w[i] += float(std::exp(-q));
          // The cell's argmax again, over every class's sum.
          int winner = -1;
          float top = 0.001f;
          for (int k = 0; k <= kMaxClasses; ++k)
            if (!weights_[std::size_t(k)].empty() && weights_[std::size_t(k)][i] > top)
              top = weights_[std::size_t(k)][i], winner = k;
          (void)table_.setCell(i, winner < 0 || winner == kMaxClasses ? ClassBits(0)
                                                                      : ClassBits(1u << winner));
        }
  }
  const ColorTable& table() const override { return table_; }

 private:
  static constexpr int kY = 5, kUV = 10;
  std::array<std::vector<float>, kMaxClasses + 1> weights_;  // the last: background
  ColorTable table_;
};

// B-Human's 2009 ControllerQt (alon/bhuman2009fork 82c1bd4): a click sets, for the
// clicked pixel (image radius 0, their default), the cube of +-2 cells (colour-space
// radius 2, their default) around its cell to the class: replace mode.
class Bhuman2009Method : public CalibrationMethod {
 public:
  SegmentationMode mode() const override { return SegmentationMode::Plain; }
  void stroke(const ImageView& frame, int x, int y, int classBit) override {
    std::uint8_t p[3];
    pixelAt(frame, x, y, p);
    if (classBit == kNoClass)  // their class none
      table_.paint(Ycbcr{p[0], p[1], p[2]}, 2, PaintOp::Clear, 0);
    else
      table_.paint(Ycbcr{p[0], p[1], p[2]}, 2, PaintOp::SetExclusive, ClassBits(1u << classBit));
  }
  const ColorTable& table() const override { return table_; }

 private:
  ColorTable table_;
};

}  // namespace

std::unique_ptr<CalibrationMethod> makeCalibrationMethod(CalibrationStrategy strategy,
                                                         const SimOptions& options) {
  switch (strategy) {
    case CalibrationStrategy::Ambiguous:
      return std::make_unique<BrushMethod>(PaintOp::Add, SegmentationMode::Ambiguous, options);
    case CalibrationStrategy::Plain:
      return std::make_unique<BrushMethod>(PaintOp::SetExclusive, SegmentationMode::Plain, options);
    case CalibrationStrategy::ModeFilter:
      return std::make_unique<BrushMethod>(PaintOp::SetExclusive, SegmentationMode::ModeFilter,
                                           options);
    case CalibrationStrategy::Autocal:
      return std::make_unique<AutocalMethod>(options);
    case CalibrationStrategy::SslVision:
      return std::make_unique<SslVisionMethod>();
    case CalibrationStrategy::Runswift:
      return std::make_unique<RunswiftMethod>();
    case CalibrationStrategy::Bhuman2009:
      return std::make_unique<Bhuman2009Method>();
  }
  return nullptr;
}

}  // namespace ctab
