// ctab experiment rolling-shutter: the paper's bearing experiment (Fig. 6) by
// simulation. Writes DIR/rolling_shutter.csv and DIR/rolling_shutter.png and prints
// one line per method: "METHOD std_deg=X nostop_std_deg=Y" (X with the head's stop
// in the middle of each sweep, as the paper's headline figures; Y without it).
#include <cstdio>
#include <filesystem>
#include <memory>

#include "ctab/rolling_shutter_experiment.h"

#include "command.h"

namespace ctab::cli {
namespace {

struct ExperimentOptions {
  std::string out;
  RollingShutterExperimentParams params;
};

int runRollingShutter(const ExperimentOptions& options) {
  std::error_code ec;
  std::filesystem::create_directories(options.out, ec);
  if (!std::filesystem::is_directory(options.out))
    return fail(options.out + ": cannot create the directory");
  auto result = runRollingShutterExperiment(options.params);
  if (!result) return fail(result.error().message);
  const std::string csv = options.out + "/rolling_shutter.csv",
                    png = options.out + "/rolling_shutter.png";
  if (Status s = writeExperimentCsv(csv, result.value()); !s) return fail(s.error().message);
  if (Status s = writeExperimentPlot(png, result.value()); !s) return fail(s.error().message);
  for (int m = 0; m < kBearingMethods; ++m)
    std::printf("%s std_deg=%.3f nostop_std_deg=%.3f\n", methodName(BearingMethod(m)),
                result->withStop.stdDeg[std::size_t(m)],
                result->withoutStop.stdDeg[std::size_t(m)]);
  std::fprintf(stderr,
               "ctab: %d and %d frames measured (with and without the stop); wrote %s and %s\n",
               result->withStop.measured, result->withoutStop.measured, csv.c_str(), png.c_str());
  return kExitOk;
}

}  // namespace

Command addExperimentCommand(CLI::App& app) {
  auto options = std::make_shared<ExperimentOptions>();
  CLI::App* sub =
      app.add_subcommand("experiment", "Reproduce the paper's experiments by simulation.");
  sub->require_subcommand(1);
  CLI::App* rs = sub->add_subcommand(
      "rolling-shutter",
      "Röfer 2007, Fig. 6: the bearing of a static ball seen by a panning camera with a rolling "
      "shutter, without compensation and with four kinds of it. Writes OUT/rolling_shutter.csv and "
      "OUT/rolling_shutter.png; prints 'METHOD std_deg=X nostop_std_deg=Y' per method.");
  rs->add_option("--out", options->out, "Output directory")->required();
  rs->add_option("--seed", options->params.seed,
                 "Seed of the camera noise and frame phase (default 1)");
  rs->add_option("--rate", options->params.panRateDegPerS,
                 "Pan rate of the head in deg/s (default 300)")
      ->check(CLI::Range(1.0, 3000.0));
  rs->add_option("--tilt", options->params.cameraTiltDeg,
                 "The camera's tilt on the head in degrees, > 0 looking down (default 20)")
      ->check(CLI::Range(-60.0, 60.0));
  rs->add_option("--ball-elevation", options->params.ballElevationDeg,
                 "The ball's direction in degrees above (> 0) or below the horizon (default -5)")
      ->check(CLI::Range(-80.0, 80.0));
  return {rs, [options]() { return runRollingShutter(*options); }};
}

}  // namespace ctab::cli
