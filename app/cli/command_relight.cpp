// ctab relight INPUT... --out DIR: the frames under other light (issue 31), written
// with the same names and in the same formats, for sweeps a script runs itself and
// to look at. Truth is not touched: a relit frame's classes are the original's.
#include <filesystem>
#include <memory>

#include "ctab/image_io.h"
#include "ctab/lighting.h"

#include "command.h"
#include "frame_input.h"

namespace ctab::cli {
namespace {

namespace fs = std::filesystem;

struct RelightOptions {
  Lighting lighting;
  FrameOptions frames;
  std::string out;
  std::vector<std::string> inputs;
};

int runRelight(const RelightOptions& options) {
  if (const Status ok = validate(options.lighting); !ok) return fail(ok.error().message);
  auto format = parseFrameFormat(options.frames);
  if (!format) return fail(format.error().message);
  std::error_code ec;
  fs::create_directories(options.out, ec);
  if (ec) return fail(options.out + ": cannot create the folder: " + ec.message());
  for (const std::string& input : options.inputs) {
    const fs::path target = fs::path(options.out) / fs::path(input).filename();
    // Relighting a frame onto itself would lose the original light.
    if (fs::exists(target) && fs::equivalent(target, input, ec))
      return fail(input + ": --out is the frame's own folder; relit frames go elsewhere");
    const Status written = format->raw
                               ? relightRawFile(input, target.string(), *format->raw, format->width,
                                                format->height, options.lighting)
                               : relightImageFile(input, target.string(), options.lighting);
    if (!written) return fail(written.error().message);
  }
  std::printf("relit %zu %s (%s) into %s\n", options.inputs.size(),
              options.inputs.size() == 1 ? "frame" : "frames", options.lighting.describe().c_str(),
              options.out.c_str());
  return kExitOk;
}

}  // namespace

Command addRelightCommand(CLI::App& app) {
  auto options = std::make_shared<RelightOptions>();
  CLI::App* sub = app.add_subcommand(
      "relight",
      "Write frames as the camera would see them under other light (docs/LIGHTING.md): "
      "the same names and formats in --out DIR; truth is unchanged.");
  sub->add_option("--exposure", options->lighting.exposure,
                  "Gain on every channel, clipping at white (default 1: the original light)");
  sub->add_option("--white-balance", options->lighting.whiteBalance,
                  "Kelvin the light is bluer (+) or warmer (-) than the camera balances for "
                  "(default 0)");
  sub->add_option("--gradient", options->lighting.gradient,
                  "Uneven light: exposure from 1-G at the left edge to 1+G at the right "
                  "(default 0)");
  addFrameOptions(*sub, options->frames);
  sub->add_option("--out", options->out, "Folder for the relit frames")->required();
  sub->add_option("INPUT", options->inputs, "Frames: image files, or raw with --raw/--size")
      ->required();
  return {sub, [options]() { return runRelight(*options); }};
}

}  // namespace ctab::cli
