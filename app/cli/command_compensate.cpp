// ctab compensate: rolling-shutter compensation of points. Reads lines "x y" on
// stdin, writes the corrected points (or, with --inverse, the recorded ones) as
// "x y" lines with %.17g, in the same order. Blank lines are skipped. Any bad
// parameter, malformed line or point that cannot be mapped: exit 2, one line on
// stderr (with the input's line number), and nothing on stdout.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>

#include "ctab/compensation.h"

#include "command.h"
#include "number_list.h"

namespace ctab::cli {
namespace {

struct CompensateOptions {
  std::string camera, rPrev, rCur, model = "paper";
  double dt = 0, rate = 30, refFraction = 0.75;
  bool inverse = false;
};

Result<Eigen::Matrix3d> parseMatrix(const std::string& text, const std::string& what) {
  auto v = parseNumberList(text, 9, what);
  if (!v) return v.error();
  Eigen::Matrix3d m;
  for (int i = 0; i < 9; ++i)
    m(i / 3, i % 3) = v.value()[std::size_t(i)];  // row-major
  return m;
}

Result<MotionSpec> parseMotion(const CompensateOptions& o) {
  MotionSpec spec;
  auto cam = parseNumberList(o.camera, 5, "--camera f,cx,cy,W,H");
  if (!cam) return cam.error();
  const auto& c = cam.value();
  if (c[3] != std::floor(c[3]) || c[4] != std::floor(c[4]) || std::abs(c[3]) > 1e6 ||
      std::abs(c[4]) > 1e6)
    return Error{"--camera: W and H must be whole numbers of pixels"};
  spec.camera = {c[0], c[1], c[2], int(c[3]), int(c[4])};
  auto prev = parseMatrix(o.rPrev, "--r-prev");
  if (!prev) return prev.error();
  auto cur = parseMatrix(o.rCur, "--r-cur");
  if (!cur) return cur.error();
  spec.rPrev = prev.value();
  spec.rCur = cur.value();
  spec.dt = o.dt;
  spec.frameRate = o.rate;
  spec.refFraction = o.refFraction;
  return spec;
}

int runCompensate(const CompensateOptions& options) {
  auto model = parseCompensationModel(options.model);
  if (!model) return fail("--model: '" + options.model + "' is not paper or exact");
  auto spec = parseMotion(options);
  if (!spec) return fail(spec.error().message);
  auto motion = RollingShutterMotion::create(spec.value());
  if (!motion) return fail(motion.error().message);
  std::string out, line;
  char buf[80];
  for (long number = 1; std::getline(std::cin, line); ++number) {
    std::istringstream fields(line);
    std::string xs, ys, extra;
    fields >> xs >> ys;
    if (xs.empty()) continue;  // a blank line
    Point2 p;
    if (ys.empty() || (fields >> extra) || !parseFiniteNumber(xs, p.x) ||
        !parseFiniteNumber(ys, p.y))
      return fail("stdin line " + std::to_string(number) +
                  ": expected two finite numbers 'x y', got '" + line + "'");
    Point2 q;
    const bool ok =
        options.inverse ? motion->uncorrectPoint(p, *model, q) : motion->correctPoint(p, *model, q);
    if (!ok) {
      const Error e = options.inverse ? motion->uncorrect(p, *model).error()
                                      : motion->correct(p, *model).error();
      return fail("stdin line " + std::to_string(number) + ": " + e.message);
    }
    std::snprintf(buf, sizeof buf, "%.17g %.17g\n", q.x, q.y);
    out += buf;
  }
  std::fwrite(out.data(), 1, out.size(), stdout);
  return kExitOk;
}

}  // namespace

Command addCompensateCommand(CLI::App& app) {
  auto o = std::make_shared<CompensateOptions>();
  CLI::App* sub = app.add_subcommand(
      "compensate",
      "Rolling-shutter compensation (Röfer 2007, eq. 1, or the exact rotational model): reads "
      "lines 'x y' of recorded pixels on stdin and writes the corrected pixels (--inverse: "
      "corrected to recorded) as 'x y' lines, %.17g, in the same order.");
  sub->add_option("--camera", o->camera,
                  "f,cx,cy,W,H: focal length and optical centre in pixels, image size")
      ->required();
  sub->add_option("--dt", o->dt, "Seconds between the two orientations")->required();
  sub->add_option("--r-prev", o->rPrev, "Orientation dt earlier: 9 numbers, row-major")->required();
  sub->add_option("--r-cur", o->rCur, "Orientation at the reference row: 9 numbers, row-major")
      ->required();
  sub->add_option("--model", o->model, "paper (equation 1, default) or exact");
  sub->add_option("--rate", o->rate, "Frame rate in Hz (default 30)");
  sub->add_option("--ref-fraction", o->refFraction,
                  "Fraction of the frame recorded when --r-cur was measured (default 0.75)");
  sub->add_flag("--inverse", o->inverse, "Map corrected pixels back to recorded ones");
  return {sub, [o]() { return runCompensate(*o); }};
}

}  // namespace ctab::cli
