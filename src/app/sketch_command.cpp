// relievo sketch INPUT -o DIR [--size N] [--yaw D --pitch D] [--seed N] [--pencil P] [--cell PX]
//   [--density F] [--k1 K] [--k2 K] [--contrast W1,W2] [--sharpen A] [--epsilon E] [--sigma S]
//   [--threshold T] [--length MIN,MAX] [--tip PX] [--grain PX] [--roughness R] [--light I] [--shape W]
//   [--blend B] [--wipe A] [--svg [--width-mm W]] [--quiet]
// The pencil sketch of a photograph (PNG / JPEG) or of a model (through the canvas; its detail layer
// selects harder pencils and denser strokes): sketch.png, direction.png, report.json and with --svg
// strokes.svg, all or nothing.
#include <algorithm>
#include <cctype>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "app/commands.h"
#include "app/shared_options.h"
#include "app/stroke_options.h"
#include "core/error.h"
#include "core/file_io.h"
#include "core/png.h"
#include "core/progress.h"
#include "core/report.h"
#include "core/srgb.h"
#include "mesh/texture.h"
#include "pipeline/pipeline.h"
#include "pipeline/staged_folder.h"
#include "sketch/portrait.h"
#include "sketch/regions.h"
#include "sketch/sketch.h"
#include "vector/polygon_raster.h"
#include "vector/svg_writer.h"

namespace relievo {

namespace {

struct SketchOptions {
  std::string input;
  std::string output;
  CameraOptions camera;
  uint64_t seed = 1;
  std::vector<float> contrast;
  std::vector<float> length;
  std::string regions;   ///< --regions FILE
  std::string portrait;  ///< --portrait NX,NY,EX,EY
  bool svg = false;
  float width_mm = 200.0f;
  SketchParams params;
  CommonOptions common;
};

bool is_picture(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return extension == ".png" || extension == ".jpg" || extension == ".jpeg";
}

// What the sketch is drawn from, and what report.json says about it.
struct LoadedInput {
  SketchInput sketch;
  nlohmann::json report;
  int source_width = 0, source_height = 0;  ///< the pixels regions are given in: the picture's, the canvas's
};

LoadedInput load_picture(const SketchOptions& o, StageTimer& timer) {
  if (o.camera.yaw_option->count() || o.camera.pitch_option->count())
    throw UsageError("--yaw and --pitch apply to a model, not to the picture " + o.input);
  timer.begin("load");
  const std::vector<uint8_t> bytes = read_file(o.input);
  const DecodedTexture decoded = decode_texture(bytes.data(), bytes.size());
  if (!decoded.ok()) throw InputError(o.input, decoded.problem);
  if (decoded.image.width < 1 || decoded.image.height < 1) throw InputError(o.input, "the picture is empty");
  LoadedInput loaded;
  Image<float> luminance = luminance_of(decoded.image);
  const int width = decoded.image.width, height = decoded.image.height;
  if (o.camera.size_option->count()) {
    timer.begin("resample");
    const int h = std::max(1, int(std::lround(double(o.camera.size) * height / width)));
    luminance = resample(luminance, o.camera.size, h);
  }
  loaded.sketch.luminance = std::move(luminance);
  loaded.report = {{"kind", "picture"}, {"width", width}, {"height", height}};
  loaded.source_width = width;
  loaded.source_height = height;
  return loaded;
}

// The grey a model's silhouette pixels get: a thin dark line the feature lines follow, as a draughtsman
// draws the outline of a light form on light paper.
constexpr float kOutline = 0.3f;

// The mask grown by one pixel (3 × 3 maximum): an outline wide enough for the pencil's stamps to stay on.
Image<uint8_t> widened(const Image<uint8_t>& mask) {
  Image<uint8_t> out(mask.width, mask.height);
  for (int y = 0; y < mask.height; ++y)
    for (int x = 0; x < mask.width; ++x)
      for (int j = -1; j <= 1 && !out(x, y); ++j)
        for (int i = -1; i <= 1 && !out(x, y); ++i) out(x, y) = mask.clamped(x + i, y + j);
  return out;
}

LoadedInput load_model(const SketchOptions& o, StageTimer& timer) {
  const Verbosity verbosity{o.common.quiet};
  PipelineParams pipeline;
  pipeline.seed = o.seed;
  o.camera.apply(pipeline.canvas);
  const LoadedMesh mesh = load_command_model(o.input, verbosity, timer);
  const PipelineResult run = run_command_pipeline(o.input, mesh.mesh, pipeline, Stage::canvas, timer);
  const Canvas& canvas = run.canvas.canvas;
  LoadedInput loaded;
  SketchInput& input = loaded.sketch;
  input.luminance = Image<float>(canvas.width, canvas.height, 1.0f);  // white paper off the model
  input.detail = Image<float>(canvas.width, canvas.height, 0.0f);
  const Image<uint8_t> outline = widened(canvas.silhouette);
  for (size_t i = 0; i < input.luminance.pixels.size(); ++i) {
    if (outline.pixels[i]) input.luminance.pixels[i] = kOutline;
    if (canvas.object_id.pixels[i] == kBackground) continue;
    const glm::vec3 c = canvas.target.pixels[i];
    const float luma = srgb_encode(luminance(c));
    input.luminance.pixels[i] = outline.pixels[i] ? std::min(luma, kOutline) : luma;
    input.detail.pixels[i] = std::clamp(canvas.detail.pixels[i], 0.0f, 1.0f);
  }
  loaded.report = {{"kind", "model"},
                   {"load", load_report_json(mesh.report)},
                   {"yaw_degrees", pipeline.canvas.framing.yaw_degrees},
                   {"pitch_degrees", pipeline.canvas.framing.pitch_degrees}};
  loaded.source_width = canvas.width;
  loaded.source_height = canvas.height;
  return loaded;
}

// Each region's name and pencil, for report.json.
std::vector<std::string> region_names(const std::vector<SketchRegion>& regions) {
  std::vector<std::string> names;
  for (const SketchRegion& region : regions) names.push_back(region.name + " (" + region.pencil + ")");
  return names;
}

// The regions of --portrait (the face template on the picture, refined by the snake) and then --regions
// (listed last, so they win where they overlap), given in the source's pixels and scaled to the sketch's
// size, with their label image.
void attach_regions(const SketchOptions& o, const LoadedInput& loaded, SketchInput* input, StageTimer& timer) {
  if (o.portrait.empty() && o.regions.empty()) return;
  timer.begin("regions");
  const int w = input->luminance.width, h = input->luminance.height;
  const float scale = float(w) / float(loaded.source_width);
  if (!o.portrait.empty()) {
    PortraitParams portrait;
    portrait.points = parse_portrait_points(o.portrait, loaded.source_width, loaded.source_height);
    portrait.points.nose_tip *= scale;
    portrait.points.eyebrow_centre *= scale;
    for (SketchRegion& region : portrait_regions(input->luminance, portrait)) input->regions.push_back(std::move(region));
  }
  if (!o.regions.empty())
    for (SketchRegion& region : read_regions(o.regions, loaded.source_width, loaded.source_height)) {
      for (glm::vec2& p : region.polygon) p *= scale;
      input->regions.push_back(std::move(region));
    }
  input->labels = region_labels(input->regions, w, h);
}

SketchParams sketch_params(const SketchOptions& o) {
  SketchParams p = o.params;
  if (!o.contrast.empty()) {
    if (o.contrast.size() != 2) throw UsageError("--contrast takes two weights W1,W2");
    p.contrast = {o.contrast[0], o.contrast[1]};
    if (!p.contrast.monotone())
      throw UsageError("--contrast: W1 - W2 must not exceed 1/3 (the curve must be monotone)");
  }
  if (!o.length.empty()) {
    if (o.length.size() != 2 || o.length[0] > o.length[1])
      throw UsageError("--length takes MIN,MAX with MIN <= MAX");
    p.strokes.length_min = o.length[0];
    p.strokes.length_max = o.length[1];
  }
  return p;
}

nlohmann::json parameters_json(const SketchOptions& o, const SketchParams& p, int width, int height) {
  return {{"size", {width, height}},
          {"seed", o.seed},
          {"pencil", p.defaults.pencil},
          {"cell", p.defaults.cell_size},
          {"density", p.defaults.density},
          {"k1", p.defaults.k1},
          {"k2", p.defaults.k2},
          {"contrast", {p.contrast.w1, p.contrast.w2}},
          {"sharpen", p.sharpen},
          {"epsilon", p.lines.separation},
          {"sigma", p.lines.sigma},
          {"threshold", p.lines.threshold},
          {"length", {p.strokes.length_min, p.strokes.length_max}},
          {"strokes_per_cell", p.strokes.strokes_per_cell},
          {"tip", p.pencil.tip},
          {"grain", p.paper.grain},
          {"roughness", p.paper.roughness},
          {"light", p.light.light},
          {"shape", p.light.shape},
          {"blend", p.light.blend},
          {"wipe", p.wipe},
          {"density_max", p.density_max},
          {"tone_levels", kToneLevels}};
}

nlohmann::json counts_json(const SketchCounts& c) {
  nlohmann::json grades = nlohmann::json::object();
  for (int g = 0; g < kPencilGrades; ++g)
    if (c.strokes_per_grade[size_t(g)]) grades[pencil_name(g)] = c.strokes_per_grade[size_t(g)];
  return {{"strokes", c.strokes},
          {"drawn_strokes", c.drawn},
          {"representatives", c.paths.representatives},
          {"interpolated", c.paths.interpolated},
          {"bottom_cells", c.paths.bottom_cells},
          {"top_cells", c.paths.top_cells},
          {"widened_cells", c.paths.widened_cells},
          {"blank_cells", c.paths.blank_cells},
          {"hatched_cells", c.paths.hatched_cells},
          {"edge_pixels", c.edge_pixels},
          {"line_pixels", c.line_pixels},
          {"graphite_points", c.graphite_points},
          {"wipes", c.wipes},
          {"strokes_per_pencil", grades}};
}

void run_sketch(const SketchOptions& options) {
  Progress progress("sketch", progress_wanted(options.common.quiet));
  StageTimer timer([&progress](const std::string& stage) { progress.stage(stage); });
  const SketchParams params = sketch_params(options);
  LoadedInput loaded = is_picture(options.input) ? load_picture(options, timer) : load_model(options, timer);
  attach_regions(options, loaded, &loaded.sketch, timer);
  const SketchResult sketch = render_sketch(loaded.sketch, params, options.seed, &timer);
  const int width = sketch.picture.width, height = sketch.picture.height;
  std::string svg;
  if (options.svg) {
    timer.begin("svg");
    svg = svg_document(sketch_drawing(sketch, params), SvgParams{options.width_mm});
  }
  timer.begin("write");
  StagedFolder folder(options.output);
  write_png(folder.path() / "sketch.png", grey8(sketch.picture));
  write_png(folder.path() / "direction.png", direction_image(sketch.lines));
  if (options.svg) write_file_atomic(folder.path() / "strokes.svg", svg);
  timer.end();
  nlohmann::json report = {{"input", options.input},
                           {"source", loaded.report},
                           {"parameters", parameters_json(options, params, width, height)},
                           {"counts", counts_json(sketch.counts)},
                           {"regions", region_names(loaded.sketch.regions)},
                           {"peak_memory_mib", peak_memory_mib()}};
  if (options.svg) report["svg_bytes"] = svg.size();
  report["timings_ms"] = timer.json();
  write_json(folder.path() / "report.json", report);
  folder.publish();
  progress.finish();
  announce(options.common, "wrote " + options.output + "/{sketch.png,direction.png," +
                               (options.svg ? "strokes.svg," : "") + "report.json} (" +
                               std::to_string(sketch.counts.strokes) + " strokes)");
}

std::vector<std::string> pencil_names() {
  std::vector<std::string> names;
  for (int g = 0; g < kPencilGrades; ++g) names.push_back(pencil_name(g));
  return names;
}

void add_region_options(CLI::App& cmd, SketchOptions& o) {
  SketchRegion& r = o.params.defaults;
  cmd.add_option("--pencil", r.pencil, "Pencil: 9H (hardest) … H, F, HB, B … 8B (softest) (default HB)")
      ->check(CLI::IsMember(pencil_names()));
  cmd.add_option("--cell", r.cell_size,
                 "Bottom grid cell, pixels; top cells are its 3 x 3 subdivision (default 24)")
      ->check(finite_range(15, 36));
  cmd.add_option("--density", r.density, "Multiplier of the strokes per cell (default 1)")
      ->check(finite_range(0, 10));
  cmd.add_option("--k1", r.k1, "Weight of a cell's mean darkness in its stroke count (default 1)")
      ->check(finite_range(0, 100));
  cmd.add_option("--k2", r.k2,
                 "Weight of a cell's differential-histogram entropy in its stroke count (default 1)")
      ->check(finite_range(0, 100));
}

void add_drawing_options(CLI::App& cmd, SketchOptions& o) {
  SketchParams& p = o.params;
  cmd.add_option("--contrast", o.contrast,
                 "Contrast curve weights W1,W2 of the cubic B-spline, each in [-1/3, 1/3], W1 - W2 <= 1/3 "
                 "(default -0.12,0.12)")
      ->delimiter(',')
      ->expected(2)
      ->check(finite_range(-1.0 / 3.0, 1.0 / 3.0));
  cmd.add_option("--sharpen", p.sharpen, "High-band sharpening amount (default 0.6)")
      ->check(finite_range(0, 4));
  cmd.add_option("--epsilon", p.lines.separation, "L/L separation ε, pixels (default 3)")
      ->check(finite_range(1, 32));
  cmd.add_option("--sigma", p.lines.sigma, "L/L noise Gaussian σ, pixels (default 1)")
      ->check(finite_range(0.3, 16));
  cmd.add_option("--threshold", p.lines.threshold,
                 "Least L/L response kept, luminance per pixel (default 0.02)")
      ->check(finite_range(0, 1));
  cmd.add_option("--length", o.length,
                 "Stroke length range MIN,MAX in bottom-cell widths, in (0, 4] (default 0.4,0.9)")
      ->delimiter(',')
      ->expected(2)
      ->check(finite_range(0.05, 4));
  cmd.add_option("--tip", p.pencil.tip, "Radius of the pencil tip's contact polygon, pixels (default 0.9)")
      ->check(finite_range(0.3, 16));
  cmd.add_option("--grain", p.paper.grain, "Paper grain spacing, pixels (default 1.2)")
      ->check(finite_range(0.5, 16));
  cmd.add_option("--roughness", p.paper.roughness, "Paper roughness (default 0.6)")
      ->check(finite_range(0, 1));
  cmd.add_option("--light", p.light.light, "Artificial light intensity I_light (default 0.48)")
      ->check(finite_range(0, 1));
  cmd.add_option("--shape", p.light.shape, "Shape w of the light's curve over the stroke angle (default 1.8)")
      ->check(finite_range(0, 10));
  cmd.add_option("--blend", p.light.blend, "Share β of the source intensity against the light (default 0.85)")
      ->check(finite_range(0, 1));
  cmd.add_option("--wipe", p.wipe, "Wiping of the smooth dark parts, amount (default 0.35; 0 = none)")
      ->check(finite_range(0, 1));
}

}  // namespace

void add_sketch_command(CLI::App& app) {
  auto options = std::make_shared<SketchOptions>();
  CLI::App* cmd = app.add_subcommand(
      "sketch",
      "Pencil sketch of a photograph (PNG, JPEG) or a model (sketch.png, direction.png, report.json)");
  cmd->add_option("INPUT", options->input,
                  "Picture (.png, .jpg, .jpeg) or mesh file (OBJ, PLY, OFF, STL, glTF, GLB)")
      ->required();
  add_output_option(*cmd, options->output, true);
  add_camera_options(*cmd, options->camera);
  options->camera.size_option->description(
      "Sketch width in pixels (a picture's height follows its aspect; a model's canvas is square); "
      "default: the picture's own size, 1024 for a model");
  cmd->add_option("--seed", options->seed, "Seed of every random choice (a non-negative integer)");
  add_region_options(*cmd, *options);
  add_drawing_options(*cmd, *options);
  cmd->add_option("--regions", options->regions,
                  "Regions JSON: polygons (input pixels) with their own pencil, cell, density, k1, k2 "
                  "(src/sketch/regions.h)");
  cmd->add_option("--portrait", options->portrait,
                  "NX,NY,EX,EY: nose tip and eyebrow centre (input pixels) of a face; places the face "
                  "template's nine regions, refined onto the picture's edges by a snake");
  cmd->add_flag("--svg", options->svg,
                "Also write strokes.svg: the stroke paths, grouped by pencil and tone level");
  cmd->add_option("--width-mm", options->width_mm, "Printed width of strokes.svg, mm (default 200)")
      ->check(finite_range(1, 10000));
  add_common_options(cmd, &options->common);
  cmd->callback([options] { run_sketch(*options); });
}

}  // namespace relievo
