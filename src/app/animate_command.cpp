// relievo animate MODEL -o DIR --orbit YAW0:YAW1 --frames N [--pitch D] [--style NAME] [--size N] [--seed N]
//   [--config FILE] [--fade N] [-j N] [--video [--fps N]] [--seeds-only | --seeds FILE] [--frame K] [--quiet]
// An orbit whose strokes live on the surface: frame_0000.png … (relit previews), frames.json and
// report.json (see animate/animate_job.h); --seeds-only writes the surface seeds once (seeds.json), and
// --seeds FILE --frame K renders one frame from them, so a batch manifest can render frames as jobs.
#include <memory>
#include <string>

#include "animate/animate_job.h"
#include "app/commands.h"
#include "app/shared_options.h"
#include "core/error.h"
#include "core/report.h"
#include "relief/style.h"

namespace relievo {
namespace {

struct AnimateOptions {
  std::string model, output = "animation", style, config, orbit = "0:30", seeds;
  int frames = 12, size = 512, fade = 4, frame = -1, fps = 24;
  float pitch = FramingParams{}.pitch_degrees;
  uint64_t seed = 1;
  unsigned workers = 2;
  bool video = false, seeds_only = false;
  CommonOptions common;
  CLI::Option *style_flag = nullptr, *seed_flag = nullptr, *config_flag = nullptr, *frame_flag = nullptr;
};

// "A:B" → (A, B) degrees, each finite in [-3600, 3600].
std::pair<float, float> parse_orbit(const std::string& text) {
  const size_t colon = text.find(':');
  try {
    if (colon == std::string::npos) throw std::invalid_argument("no colon");
    size_t used_a = 0, used_b = 0;
    const float a = std::stof(text.substr(0, colon), &used_a);
    const float b = std::stof(text.substr(colon + 1), &used_b);
    if (used_a != colon || used_b != text.size() - colon - 1 || !(std::abs(a) <= 3600.0f) ||
        !(std::abs(b) <= 3600.0f))
      throw std::invalid_argument("bad number");
    return {a, b};
  } catch (const std::exception&) {
    throw UsageError("--orbit: expected YAW0:YAW1 in degrees within [-3600, 3600], got '" + text + "'");
  }
}

AnimateJob resolve_job(const AnimateOptions& o) {
  nlohmann::json config;
  if (o.config_flag->count()) config = read_json(o.config);
  Style style = Style::oil;
  if (o.style_flag->count()) {
    style = parse_style(o.style);
  } else {
    config_style(config, o.config, &style);
  }
  AnimateJob job;
  job.model = o.model;
  job.folder = o.output;
  GenerateParams& params = job.params.job;
  params = style_preset(style);
  if (o.config_flag->count()) apply_params_json(config, o.config, &params);
  if (o.seed_flag->count()) params.seed = o.seed;
  params.canvas.width = o.size;
  params.canvas.height = 0;
  const auto [yaw_start, yaw_end] = parse_orbit(o.orbit);
  job.params.orbit.yaw_start = yaw_start;
  job.params.orbit.yaw_end = yaw_end;
  job.params.orbit.frames = o.frames;
  job.params.orbit.framing = params.canvas.framing;
  job.params.orbit.framing.pitch_degrees = o.pitch;
  job.params.fade_frames = o.fade;
  job.params.workers = o.workers;
  if (o.frame_flag->count()) job.frame = o.frame;
  job.seeds_file = o.seeds;
  job.seeds_only = o.seeds_only;
  job.video = o.video;
  job.fps = o.fps;
  job.quiet = o.common.quiet;
  return job;
}

}  // namespace

void add_animate_command(CLI::App& app) {
  auto o = std::make_shared<AnimateOptions>();
  CLI::App* cmd = app.add_subcommand("animate",
                                     "Render a camera orbit whose strokes live on the surface: relit frames, "
                                     "frames.json and (with --video) animation.mp4");
  cmd->add_option("MODEL", o->model, "Vertex-painted model (OBJ, PLY, OFF, STL, glTF/GLB)")->required();
  add_output_option(*cmd, o->output, false)->capture_default_str();
  cmd->add_option("--orbit", o->orbit, "Camera yaws of the first and the last frame, YAW0:YAW1 degrees")
      ->capture_default_str();
  cmd->add_option("--frames", o->frames, "Frames of the orbit")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  cmd->add_option("--pitch", o->pitch, "Camera elevation, degrees")
      ->check(finite_range(-89, 89))
      ->capture_default_str();
  o->style_flag = add_style_option(*cmd, o->style, "Style preset");
  cmd->add_option("--size", o->size, "Frame width and height, pixels")
      ->check(CLI::Range(16, 8192))
      ->capture_default_str();
  o->seed_flag = cmd->add_option("--seed", o->seed, "Seed of every random choice (default 1)");
  o->config_flag =
      cmd->add_option("--config", o->config, "JSON file overriding preset parameters (as generate)");
  cmd->add_option("--fade", o->fade, "Frames a stroke takes to fade in or out at the silhouettes (1 = none)")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd->add_option("-j,--workers", o->workers, "Frames rendered at once (0 = one per core)")
      ->check(CLI::Range(0, 1024))
      ->capture_default_str();
  cmd->add_flag("--video", o->video, "Also encode animation.mp4 with ffmpeg (frames are written either way)");
  cmd->add_option("--fps", o->fps, "Video frame rate")->check(CLI::Range(1, 120))->capture_default_str();
  CLI::Option* seeds_only =
      cmd->add_flag("--seeds-only", o->seeds_only, "Write the surface seeds (seeds.json) and stop");
  cmd->add_option("--seeds", o->seeds, "Read the surface seeds from a seeds.json instead of sampling them")
      ->check(CLI::ExistingFile)
      ->excludes(seeds_only);
  o->frame_flag = cmd->add_option("--frame", o->frame, "Render only frame K of the orbit (0-based)")
                      ->check(CLI::Range(0, 99999))
                      ->excludes(seeds_only);
  add_common_options(cmd, &o->common);
  cmd->callback([o] {
    const AnimateJobResult result = animate(resolve_job(*o));
    if (result.files.size() > 4 && !o->common.quiet) {
      announce(o->common, "wrote " + std::to_string(result.files.size()) + " files into " + o->output);
    } else {
      for (const std::filesystem::path& file : result.files) announce(o->common, "wrote " + file.string());
    }
  });
}

}  // namespace relievo
