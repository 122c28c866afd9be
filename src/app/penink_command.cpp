// relievo penink MODEL -o DIR [--size N] [--yaw D --pitch D] [--light X,Y,Z]... [--directional]
//   [--env FILE [--env-weight W]] [--tone lit|constant:T] [--albedo ...] [--base-color r,g,b] [--seed N]
//   [--directions u|v|uv|principal] [--texture hatch|crosshatch|stipple|planks] [--indication on|off]
//   [--indication-full F] [--hatching controlled|constant] [--thickness F] [--min-thickness F]
//   [--spreading S] [--jitter J] [--waviness F] [--crosshatch-from T] [--planks N] [--width-mm W]
//   [--plotter PEN_MM] [--quiet]
// Pen-and-ink rendering of a parameterised surface (Winkenbach & Salesin 1996): writes penink.svg,
// penink.png, report.json and with --plotter plotter.svg, all or nothing.
#include <algorithm>
#include <cstdint>
#include <memory>
#include <optional>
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
#include "penink/outlines.h"
#include "penink/penink.h"
#include "penink/shadow_map.h"
#include "pipeline/pipeline.h"
#include "pipeline/staged_folder.h"
#include "vector/plotter.h"
#include "vector/polygon_raster.h"
#include "vector/svg_writer.h"

namespace relievo {

namespace {

struct PeninkOptions {
  std::string model, output, env, tone = "lit", directions = "u", texture = "hatch", indication, hatching = "controlled";
  std::string domain = "auto", outlines = "on", shadows = "on";
  CameraOptions camera;
  AlbedoOptions albedo;
  std::vector<std::vector<float>> lights;
  bool directional = false;
  uint64_t seed = 1;
  float env_weight = 0.5f;
  float indication_full = 0.5f;
  float thickness = 0.003f;       ///< θ̄, canvas widths
  float min_thickness = 0.0004f;  ///< canvas widths
  float spreading = 4.0f;
  float jitter = 0.15f;
  float waviness = 0.0003f;       ///< canvas widths
  float crosshatch_from = 0.5f;
  int planks = 8;
  float width_mm = 200.0f;
  float pen_mm = 0.0f;
  CommonOptions common;
};

// "constant:T" → T; "lit" → none. @throws UsageError otherwise.
std::optional<float> parse_tone(const std::string& text) {
  if (text == "lit") return std::nullopt;
  const std::string prefix = "constant:";
  if (text.rfind(prefix, 0) == 0) {
    const std::string number = text.substr(prefix.size());
    size_t used = 0;
    float value = 0.0f;
    try {
      value = std::stof(number, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == number.size() && used > 0 && value >= 0.0f && value <= 1.0f) return value;
  }
  throw UsageError("--tone: '" + text + "' is not lit or constant:T with T in [0, 1]");
}

PipelineParams pipeline_params(const PeninkOptions& o) {
  PipelineParams pipeline;
  pipeline.seed = o.seed;
  CanvasParams& canvas = pipeline.canvas;
  o.camera.apply(canvas);
  canvas.base_color = glm::vec3(1.0f);  // white paper where no material colours the surface: highlights stay white
  o.albedo.apply(canvas);
  canvas.surface_layers = true;
  canvas.directional_light = o.directional;
  if (!o.lights.empty()) canvas.light_position = glm::vec3(o.lights[0][0], o.lights[0][1], o.lights[0][2]);
  for (const std::vector<float>& light : o.lights)
    if (o.directional && glm::length(glm::vec3(light[0], light[1], light[2])) == 0.0f)
      throw UsageError("--light: a directional light needs a non-zero direction");
  if (o.directions == "principal") pipeline.strokes.shape.direction = DirectionSource::curvature;
  return pipeline;
}

PeninkParams penink_params(const PeninkOptions& o, int width) {
  PeninkParams p;
  const float px = float(width);
  p.directions = o.directions == "v" ? HatchDirections::v
                 : o.directions == "uv" ? HatchDirections::uv
                 : o.directions == "principal" ? HatchDirections::principal
                                               : HatchDirections::u;
  p.texture = o.texture == "crosshatch" ? PeninkTexture::crosshatch
              : o.texture == "stipple"  ? PeninkTexture::stipple
              : o.texture == "planks"   ? PeninkTexture::planks
                                        : PeninkTexture::hatch;
  p.indication = o.indication.empty() ? p.texture != PeninkTexture::hatch : o.indication == "on";
  p.indication_full = o.indication_full;
  p.tone.constant = parse_tone(o.tone);
  for (const std::vector<float>& l : o.lights) p.tone.lights.push_back({glm::vec3(l[0], l[1], l[2]), o.directional});
  if (!o.env.empty()) p.tone.environment = read_environment(o.env);
  p.tone.environment_weight = o.env_weight;
  p.thickness_max = std::max(0.05f, o.thickness * px);
  p.ink.thickness_min = std::min(p.thickness_max, o.min_thickness * px);
  p.ink.thickness_jitter = o.jitter;
  p.ink.waviness = o.waviness * px;
  p.ink.dash_period = std::max(1.0f, 4.0f * p.thickness_max);
  p.ink.wave_length = std::max(8.0f, 32.0f * p.thickness_max);
  p.layout.spreading = o.spreading;
  p.layout.constant = o.hatching == "constant";
  p.stipple.diameter = std::max(0.1f, 1.2f * p.thickness_max);
  p.stipple.offset = 0.6f * p.thickness_max;
  p.crosshatch_from = o.crosshatch_from;
  p.planks = o.planks;
  p.trace.max_step = std::max(2.0f, 4.0f * p.thickness_max);
  validate(p);
  return p;
}

nlohmann::json layers_json(const PeninkReport& report, float mm_per_px) {
  nlohmann::json layers = nlohmann::json::object();
  double total = 0.0;
  for (const auto& [name, counts] : report.layers) {
    layers[name] = {{"strokes", counts.strokes}, {"polygons", counts.polygons}, {"ink_length_mm", counts.ink_length * mm_per_px}};
    total += counts.ink_length;
  }
  return {{"layers", layers}, {"ink_length_mm", total * mm_per_px}, {"lines", report.lines},
          {"paths", report.paths}, {"path_vertices", report.path_vertices}, {"tone_max", report.tone_max},
          {"spacing_px", report.spacing}};
}

nlohmann::json parameters_json(const PeninkOptions& o, const PeninkParams& p, const CanvasParams& canvas) {
  return {{"size", canvas.width}, {"yaw_degrees", canvas.framing.yaw_degrees},
          {"pitch_degrees", canvas.framing.pitch_degrees}, {"lights", o.lights}, {"directional", o.directional},
          {"env", o.env}, {"env_weight", o.env_weight}, {"tone", o.tone}, {"directions", o.directions},
          {"texture", o.texture}, {"indication", p.indication}, {"indication_full", p.indication_full},
          {"hatching", o.hatching}, {"thickness_px", p.thickness_max}, {"min_thickness_px", p.ink.thickness_min},
          {"spreading", p.layout.spreading}, {"jitter", o.jitter}, {"waviness_px", p.ink.waviness},
          {"crosshatch_from", o.crosshatch_from}, {"planks", o.planks}, {"seed", o.seed}, {"width_mm", o.width_mm}};
}

// The plug-ins of the drawing: the outlines by edge type (o1–o4) grouped per object, and the shadow mask
// of the first light (the canvas's), into *shadow.
PeninkPlugins outline_and_shadow(const PeninkOptions& o, const Mesh& mesh, const CanvasResult& canvas,
                                 const CanvasParams& params, StageTimer& timer, ShadowResult* shadow) {
  PeninkPlugins plugins;
  if (o.outlines == "on") {
    timer.begin("outlines");
    InkOutlineParams outline;
    outline.two_sided_canvas = !params.cull_back_faces;
    plugins.outlines = outlines_by_object(extract_outlines(canvas.canvas, canvas.camera, mesh, outline),
                                          canvas.canvas, mesh.object_count());
  }
  if (o.shadows == "on") {
    timer.begin("shadows");
    ShadowParams light;
    light.light_position = params.light_position;
    light.directional_light = params.directional_light;
    *shadow = shadow_mask(canvas.canvas, canvas.camera, mesh, light);
    plugins.shadow = &shadow->mask;
  }
  return plugins;
}

void run_penink(const PeninkOptions& options) {
  const Verbosity verbosity{options.common.quiet};
  Progress progress("penink", progress_wanted(options.common.quiet));
  StageTimer timer([&progress](const std::string& stage) { progress.stage(stage); });
  const PipelineParams pipeline = pipeline_params(options);
  const PeninkParams params = penink_params(options, pipeline.canvas.width);

  const LoadedMesh loaded = load_command_model(options.model, verbosity, timer);
  timer.begin("domain");
  std::string warning;
  const SurfaceDomain domain = penink_domain(loaded.mesh, &warning, options.domain == "auto");
  if (!warning.empty()) warn(verbosity, options.model + ": " + warning);
  const PipelineResult run = run_command_pipeline(options.model, loaded.mesh, pipeline, Stage::canvas, timer);
  ShadowResult shadow;
  const PeninkPlugins plugins = outline_and_shadow(options, loaded.mesh, run.canvas, pipeline.canvas, timer, &shadow);
  const PeninkResult art = render_penink(loaded.mesh, run.canvas, domain, params, plugins, options.seed, &timer);
  const int width = art.drawing.width, height = art.drawing.height;
  const float mm_per_px = options.width_mm / float(width);

  timer.begin("raster");
  const Image<uint8_t> picture = grey8(rasterize_drawing(art.drawing));
  timer.begin("svg");
  const std::string svg = svg_document(art.drawing, SvgParams{options.width_mm});
  PenPlan plan;
  std::string plotter;
  if (options.pen_mm > 0.0f) {
    timer.begin("plotter");
    const float pen_px = options.pen_mm / mm_per_px;
    plan = plan_pen_order(pen_passes(art.plotter_strokes, pen_px));
    plotter = plotter_svg(plan, width, height, options.width_mm, pen_px);
  }
  timer.begin("write");
  StagedFolder folder(options.output);
  write_file_atomic(folder.path() / "penink.svg", svg);
  if (!plotter.empty()) write_file_atomic(folder.path() / "plotter.svg", plotter);
  write_png(folder.path() / "penink.png", picture);
  timer.end();
  nlohmann::json report = {
      {"model", options.model},
      {"load", load_report_json(loaded.report)},
      {"domain", {{"charts", domain.chart_count},
                  {"source", domain.from_texcoords ? "TEXCOORD_0" : "computed"},
                  {"warning", warning}}},
      {"shadowed_pixels", shadow.shadowed_pixels},
      {"parameters", parameters_json(options, params, pipeline.canvas)},
      {"counts", layers_json(art.report, mm_per_px)},
      {"svg_bytes", svg.size()},
      {"plotter", plotter_report_json(plan, options.pen_mm, mm_per_px)},
      {"peak_memory_mib", peak_memory_mib()}};
  report["timings_ms"] = timer.json();
  write_json(folder.path() / "report.json", report);
  folder.publish();
  progress.finish();
  size_t strokes = 0;
  for (const auto& [name, counts] : art.report.layers) strokes += counts.strokes;
  announce(options.common, "wrote " + options.output + "/{penink.svg,penink.png," +
                               (plotter.empty() ? "" : "plotter.svg,") + "report.json} (" +
                               std::to_string(strokes) + " strokes)");
}

void add_style_options(CLI::App& cmd, PeninkOptions& o) {
  cmd.add_option("--domain", o.domain,
                 "auto: the model's TEXCOORD_0 where usable, else computed charts (LSCM); computed: always "
                 "the computed charts (default auto)")
      ->check(CLI::IsMember({"auto", "computed"}));
  cmd.add_option("--outlines", o.outlines, "Outlines along the edges of the visible surfaces (default on)")
      ->check(CLI::IsMember({"on", "off"}));
  cmd.add_option("--shadows", o.shadows, "Shadow hatching where the first light does not reach (default on)")
      ->check(CLI::IsMember({"on", "off"}));
  cmd.add_option("--directions", o.directions, "Stroke directions in the parameter domain (default u)")
      ->check(CLI::IsMember({"u", "v", "uv", "principal"}));
  cmd.add_option("--texture", o.texture, "Stroke texture (default hatch)")
      ->check(CLI::IsMember({"hatch", "crosshatch", "stipple", "planks"}));
  cmd.add_option("--indication", o.indication,
                 "Draw texture in full only where the red channel is high (default: on for crosshatch, "
                 "stipple and planks, off for hatch)")
      ->check(CLI::IsMember({"on", "off"}));
  cmd.add_option("--indication-full", o.indication_full, "Red value from which texture is drawn in full (default 0.5)")
      ->check(finite_range(0.001, 1));
  cmd.add_option("--hatching", o.hatching,
                 "controlled (density and thickness follow the stretching) or constant (even iso-lines)")
      ->check(CLI::IsMember({"controlled", "constant"}));
  cmd.add_option("--thickness", o.thickness, "Maximum stroke thickness, canvas widths (default 0.003)")
      ->check(finite_range(0.0001, 0.05));
  cmd.add_option("--min-thickness", o.min_thickness,
                 "Thinnest solid stroke, canvas widths; thinner ones are dashed (default 0.0004)")
      ->check(finite_range(0, 0.05));
  cmd.add_option("--spreading", o.spreading, "Spreading factor sigma of the filler recursion (default 4)")
      ->check(finite_range(1, 8));
  cmd.add_option("--jitter", o.jitter, "Relative thickness variation along a stroke (default 0.15)")
      ->check(finite_range(0, 1));
  cmd.add_option("--waviness", o.waviness, "Sideways wave of the strokes, canvas widths (default 0.0003)")
      ->check(finite_range(0, 0.05));
  cmd.add_option("--crosshatch-from", o.crosshatch_from, "Tone above which crosshatch adds its second direction (default 0.5)")
      ->check(finite_range(0, 0.99));
  cmd.add_option("--planks", o.planks, "Boards across each chart for --texture planks (default 8)")
      ->check(CLI::Range(1, 1000));
}

}  // namespace

void add_penink_command(CLI::App& app) {
  auto options = std::make_shared<PeninkOptions>();
  CLI::App* cmd = app.add_subcommand(
      "penink", "Pen-and-ink illustration of a parameterised surface: controlled-density hatching (SVG, PNG, report.json)");
  cmd->add_option("MODEL", options->model, "Mesh file with texture coordinates (OBJ, glTF, GLB, ...)")->required();
  add_output_option(*cmd, options->output, true);
  add_camera_options(*cmd, options->camera);
  add_lights_option(*cmd, "--light", options->lights,
                    "View-space light position x,y,z (camera units), repeatable (default: a key light above-left)",
                    -1e6, 1e6);
  cmd->add_flag("--directional", options->directional, "Treat every --light as a direction toward the light");
  cmd->add_option("--env", options->env, "Equirectangular environment map (PNG or JPEG) looked up by the normal");
  cmd->add_option("--env-weight", options->env_weight, "Share of the light the environment gives (default 0.5)")
      ->check(finite_range(0, 1));
  cmd->add_option("--tone", options->tone, "lit (from the lights and the texture) or constant:T (default lit)");
  add_albedo_options(*cmd, options->albedo, "the tone (default base colour: white)");
  cmd->add_option("--seed", options->seed, "Seed of the strokes' variation (a non-negative integer)");
  add_style_options(*cmd, *options);
  cmd->add_option("--width-mm", options->width_mm, "Printed width of penink.svg, mm (default 200)")
      ->check(finite_range(1, 10000));
  cmd->add_option("--plotter", options->pen_mm,
                  "Also write plotter.svg for a pen this wide (mm): the strokes as parallel pen passes in pen order")
      ->check(finite_range(0.05, 5));
  add_common_options(cmd, &options->common);
  cmd->callback([options] { run_penink(*options); });
}

}  // namespace relievo
