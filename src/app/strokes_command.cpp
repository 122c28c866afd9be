// relievo strokes MODEL -o DIR [--seed N] [--size N] [--yaw D] [--pitch D] [--r-min PX] [--r-max PX] [--k N]
//   [--direction contour|gradient|curvature] [--angle DEG] [--window PX] [--quiet]
// Renders the model's canvas, samples, shapes and merges its strokes and writes:
//   strokes.png  the planar stroke render (sRGB)
//   seeds.png    the Poisson seeds as dots over the canvas tinted by detail (red = dense)
//   groups.png   every stroke as a thin dash along its direction, one colour per group
//   strokes.json {"canvas":{"width","height"}, "seeds":[{"x","y","radius","detail"}],
//                 "strokes":[{"x","y","dx","dy","length","width","size","weight","object","rgb":[r,g,b]}],
//                 "groups":[[stroke indices]]} — pixels, origin top-left, y down; length and width are the
//                 footprint's extents in pixels (relative length × size), rgb linear in [0, 1]
//   report.json  counts, parameters and timings.
#include <cmath>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "app/commands.h"
#include "app/stroke_options.h"
#include "canvas/layer_images.h"
#include "canvas/render_canvas.h"
#include "core/error.h"
#include "core/file_io.h"
#include "core/parallel.h"
#include "core/png.h"
#include "core/progress.h"
#include "core/report.h"
#include "pipeline/pipeline.h"
#include "pipeline/staged_folder.h"
#include "strokes/make_strokes.h"
#include "strokes/planar_render.h"

namespace relievo {

namespace {

struct StrokesOptions {
  StrokeOptions strokes;
  std::string output;
  CommonOptions common;
};

// Three decimals are plenty for pixels and colours and keep strokes.json small.
double rounded(float v) {
  return std::round(double(v) * 1000.0) / 1000.0;
}

// A well-spread colour per group index (golden-angle hue walk).
glm::vec3 group_color(size_t index) {
  const float hue = std::fmod(float(index) * 0.618034f, 1.0f) * 6.0f;
  const float f = hue - std::floor(hue);
  const float v = 0.85f, s = 0.7f, p = v * (1.0f - s), q = v * (1.0f - s * f),
              t = v * (1.0f - s * (1.0f - f));
  switch (int(hue) % 6) {
    case 0:
      return {v, t, p};
    case 1:
      return {q, v, p};
    case 2:
      return {p, v, t};
    case 3:
      return {p, q, v};
    case 4:
      return {t, p, v};
    default:
      return {v, p, q};
  }
}

Image<Rgb8> seeds_image(const Canvas& canvas, const std::vector<Seed>& seeds) {
  Image<Rgb8> image(canvas.width, canvas.height, Rgb8(255));
  for (int y = 0; y < canvas.height; ++y)
    for (int x = 0; x < canvas.width; ++x)
      if (canvas.covered(x, y)) {
        const float d = std::clamp(canvas.detail(x, y), 0.0f, 1.0f);
        image(x, y) = to_rgb8(glm::mix(glm::vec3(0.86f), glm::vec3(1.0f, 0.72f, 0.72f), d));
      }
  for (const Seed& s : seeds)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int x = int(s.position.x) + dx, y = int(s.position.y) + dy;
        if (image.contains(x, y) && (dx == 0 || dy == 0)) image(x, y) = Rgb8(20);
      }
  return image;
}

nlohmann::json strokes_json(const Canvas& canvas, const StrokeSet& set) {
  nlohmann::json seeds = nlohmann::json::array(), strokes = nlohmann::json::array(),
                 groups = nlohmann::json::array();
  for (const Seed& s : set.seeds)
    seeds.push_back({{"x", rounded(s.position.x)},
                     {"y", rounded(s.position.y)},
                     {"radius", rounded(s.radius)},
                     {"detail", rounded(s.detail)}});
  for (const Stroke& s : set.strokes)
    strokes.push_back({{"x", rounded(s.position.x)},
                       {"y", rounded(s.position.y)},
                       {"dx", rounded(s.direction.x)},
                       {"dy", rounded(s.direction.y)},
                       {"length", rounded(s.length_px())},
                       {"width", rounded(s.width_px())},
                       {"size", rounded(s.size)},
                       {"weight", rounded(s.weight)},
                       {"object", s.object},
                       {"rgb", {rounded(s.color.r), rounded(s.color.g), rounded(s.color.b)}}});
  for (const Group& g : set.groups) groups.push_back(g.strokes);
  return {{"canvas", {{"width", canvas.width}, {"height", canvas.height}}},
          {"seeds", std::move(seeds)},
          {"strokes", std::move(strokes)},
          {"groups", std::move(groups)}};
}

// strokes.png and groups.png: the planar render of the strokes, and every stroke as a thin dash along its
// axis in its group's colour, so both the grouping and the directions show.
struct StrokeRenders {
  PlanarRender strokes, groups;
  double painted_fraction = 0.0;
};

StrokeRenders render_strokes(const PipelineResult& run, const PipelineParams& params) {
  const StrokeSet& set = run.strokes;
  const PlanarParams planar;
  std::vector<Stroke> flat = set.strokes;
  for (size_t g = 0; g < set.groups.size(); ++g)
    for (const uint32_t i : set.groups[g].strokes) {
      flat[i].color = group_color(g);
      flat[i].width = 0.0f;
    }
  PlanarParams flat_params = planar;
  flat_params.jitter = 0.0f;
  flat_params.min_width_px = 2.0f;
  // The two renders are independent and single-threaded: side by side.
  StrokeRenders renders;
  parallel_for(2, 0, [&](size_t i) {
    if (i == 0)
      renders.strokes = render_planar(set.strokes, run.width, run.height, planar, params.seed);
    else
      renders.groups = render_planar(flat, run.width, run.height, flat_params, params.seed);
  });
  const Canvas& canvas = run.canvas.canvas;
  Image<uint8_t> mask(canvas.width, canvas.height, 0);
  for (size_t i = 0; i < mask.pixels.size(); ++i) mask.pixels[i] = canvas.object_id.pixels[i] != kBackground;
  renders.painted_fraction = painted_fraction(renders.strokes, mask);
  return renders;
}

nlohmann::json strokes_report(const StrokesOptions& o, const LoadedMesh& loaded, const PipelineResult& run,
                              const PipelineParams& params, double painted) {
  const StrokeReport& r = run.strokes.report;
  nlohmann::json parameters = stroke_options_json(o.strokes);
  parameters["window_ratio"] = params.strokes.merge.ratio;
  parameters["max_group_size"] = params.strokes.merge.max_group_size;
  parameters["size_min"] = params.strokes.shape.size_min;
  parameters["size_max"] = params.strokes.shape.size_max;
  return {
      {"model", o.strokes.model},
      {"load", load_report_json(loaded.report)},
      {"parameters", parameters},
      {"canvas",
       {{"width", run.width}, {"height", run.height}, {"covered_pixels", run.canvas.report.covered_pixels}}},
      {"counts",
       {{"seeds", r.seeds},
        {"strokes", r.strokes},
        {"groups", r.groups},
        {"singletons", r.singletons},
        {"largest_group", r.largest_group},
        {"mean_group_size", r.groups ? double(r.strokes) / double(r.groups) : 0.0},
        {"sampler_fronts", r.restarts},
        {"fallback_directions", r.fallback_directions},
        {"painted_fraction", painted}}}};
}

void run_strokes(const StrokesOptions& o) {
  const Verbosity verbosity{o.common.quiet};
  Progress progress("strokes", progress_wanted(o.common.quiet));
  StageTimer timer([&progress](const std::string& stage) { progress.stage(stage); });
  PipelineParams params;
  apply_stroke_options(o.strokes, &params);
  const LoadedMesh loaded = load_command_model(o.strokes.model, verbosity, timer);
  const PipelineResult run =
      run_command_pipeline(o.strokes.model, loaded.mesh, params, Stage::strokes, timer);
  const StrokeSet& set = run.strokes;

  timer.begin("render");
  const StrokeRenders renders = render_strokes(run, params);

  timer.begin("write");
  StagedFolder folder(o.output);
  const std::filesystem::path dir = folder.path();
  // Independent files, mostly PNG encoding: one per core at a time.
  const std::function<void()> writes[] = {
      [&] { write_png(dir / "strokes.png", srgb_image(renders.strokes.color)); },
      [&] { write_png(dir / "seeds.png", seeds_image(run.canvas.canvas, set.seeds)); },
      [&] { write_png(dir / "groups.png", srgb_image(renders.groups.color)); },
      [&] { write_file_atomic(dir / "strokes.json", strokes_json(run.canvas.canvas, set).dump()); },
  };
  parallel_for(std::size(writes), 0, [&](size_t i) { writes[i](); });
  timer.end();

  nlohmann::json report = strokes_report(o, loaded, run, params, renders.painted_fraction);
  timer.add("sample", set.report.ms_sample);
  timer.add("shape", set.report.ms_shape);
  timer.add("merge", set.report.ms_merge);
  report["timings_ms"] = timer.json();
  report["peak_memory_mib"] = peak_memory_mib();
  write_json(dir / "report.json", report);
  folder.publish();
  progress.finish();
  announce(o.common, "wrote " + o.output + "/{strokes,seeds,groups}.png, strokes.json and report.json (" +
                         std::to_string(set.report.strokes) + " strokes in " +
                         std::to_string(set.report.groups) + " groups)");
}

}  // namespace

void add_strokes_command(CLI::App& app) {
  auto o = std::make_shared<StrokesOptions>();
  CLI::App* cmd = app.add_subcommand("strokes",
                                     "Sample, shape and merge a model's painterly strokes; write the planar "
                                     "stroke render, seeds, groups, strokes.json and report.json");
  add_stroke_options(cmd, &o->strokes);
  add_output_option(*cmd, o->output, true);
  add_common_options(cmd, &o->common);
  cmd->callback([o] { run_strokes(*o); });
}

}  // namespace relievo
