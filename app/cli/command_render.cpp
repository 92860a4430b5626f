// ctab render: synthetic frames with ground truth, for trying tables and for tests.
// Writes DIR/scene_SEED.png and, in --truth-out (default DIR/truth), scene_SEED.pgm.
#include <filesystem>
#include <memory>

#include "ctab/image_io.h"
#include "ctab/scene_renderer.h"

#include "command.h"
#include "frame_input.h"

namespace ctab::cli {
namespace {

struct RenderOptions {
  std::string out;
  std::string truthOut;
  std::uint64_t seed = 1;
  int count = 1;
  std::string size = "320x240";
  SceneParams scene;
};

int runRender(RenderOptions options) {
  FrameOptions sizeOnly{"yuv444", options.size};
  auto size = parseFrameFormat(sizeOnly);
  if (!size) return fail(size.error().message);
  options.scene.width = size->width;
  options.scene.height = size->height;
  if (options.truthOut.empty()) options.truthOut = options.out + "/truth";
  for (const std::string& dir : {options.out, options.truthOut}) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (!std::filesystem::is_directory(dir)) return fail(dir + ": cannot create the directory");
  }
  for (int i = 0; i < options.count; ++i) {
    options.scene.seed = options.seed + static_cast<std::uint64_t>(i);
    const RenderedScene scene = renderScene(options.scene);
    char name[32];
    std::snprintf(name, sizeof name, "scene_%03llu",
                  static_cast<unsigned long long>(options.scene.seed));
    if (Status s = writeImagePng(options.out + "/" + name + ".png", scene.image.view()); !s)
      return fail(s.error().message);
    if (Status s = writePgm(options.truthOut + "/" + name + ".pgm", scene.truth); !s)
      return fail(s.error().message);
  }
  return kExitOk;
}

}  // namespace

Command addRenderCommand(CLI::App& app) {
  auto options = std::make_shared<RenderOptions>();
  CLI::App* sub = app.add_subcommand(
      "render",
      "Render synthetic robot-soccer frames with ground truth: DIR/scene_SEED.png and "
      "TRUTH/scene_SEED.pgm (class bitsets of the default classes).");
  sub->add_option("--out", options->out, "Output directory for the frames")->required();
  sub->add_option("--truth-out", options->truthOut, "Directory for the truth (default OUT/truth)");
  sub->add_option("--seed", options->seed, "First seed (default 1); the same seed, the same frame");
  sub->add_option("--count", options->count, "Frames, seeds SEED, SEED+1, ... (default 1)")
      ->check(CLI::Range(1, 100000));
  sub->add_option("--size", options->size, "Frame size WxH (default 320x240)");
  sub->add_option("--noise", options->scene.noise, "Sensor noise, 1 = typical (default 1)")
      ->check(CLI::Range(0.0, 10.0));
  sub->add_option("--blur", options->scene.blur, "Lens blur 0..1 (default 1)")
      ->check(CLI::Range(0.0, 1.0));
  sub->add_option("--vignetting", options->scene.vignetting, "Dark, bluish corners (default 1)")
      ->check(CLI::Range(0.0, 3.0));
  sub->add_option("--light", options->scene.unevenLight, "Uneven lighting (default 1)")
      ->check(CLI::Range(0.0, 3.0));
  sub->add_option("--rolling-shutter", options->scene.rollingShutter,
                  "Horizontal skew from the top row to the bottom one, in pixels (default 0)")
      ->check(CLI::Range(-200.0, 200.0));
  return {sub, [options]() { return runRender(*options); }};
}

}  // namespace ctab::cli
