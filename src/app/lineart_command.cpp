// relievo lineart MODEL -o DIR [--size N] [--yaw D --pitch D] [--light X,Y,Z [--directional]] [--seed N]
//   [--spacing F] [--c-min C] [--c-max C] [--no-cross-hatches] [--curvature-smooth N] [--filter-sigma F]
//   [--key-ribs N] [--silhouette-width F] [--crease-angle D] [--coherence-angle D] [--min-region F]
//   [--min-coherence C]
//   [--segments FILE] [--width-mm W] [--plotter PEN_MM]
//   [--relief [--ridge-height F] [--material clay|bronze|stone] [--solid]] [--quiet]
// Line-art hatching (Rössl & Kobbelt): writes lineart.svg, lineart.png, lic.png, segments.json,
// segments.png, report.json, with --plotter plotter.svg, and with --relief the engraving of the visible ink
// (height.png, normal.png, preview.png, relief.glb and with --solid relief_solid.glb), all or nothing.
#include <cstdint>
#include <filesystem>
#include <future>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "app/commands.h"
#include "app/shared_options.h"
#include "app/stroke_options.h"
#include "core/error.h"
#include "core/file_io.h"
#include "core/png.h"
#include "core/progress.h"
#include "core/report.h"
#include "export/engraving.h"
#include "lineart/lineart.h"
#include "lineart/ridges.h"
#include "pipeline/pipeline.h"
#include "pipeline/staged_folder.h"
#include "vector/plotter.h"
#include "vector/polygon_raster.h"
#include "vector/svg_writer.h"

namespace relievo {

namespace {

struct LineartOptions {
  std::string model;
  std::string output;
  std::string segments;
  CameraOptions camera;
  std::vector<float> light;
  bool directional = false;
  bool no_cross_hatches = false;
  uint64_t seed = 1;
  float width_mm = 200.0f;
  float pen_mm = 0.0f;  ///< --plotter: pen width, mm (0 = no plotter output)
  bool relief = false;  ///< --relief: the engraving of the visible ink
  bool solid = false;   ///< --solid: its print solid too
  float ridge_height = RidgeParams{}.ridge_height;
  std::string material = "bronze";
  LineartParams params;
  CommonOptions common;
};

nlohmann::json parameters_json(const LineartOptions& o, const CanvasParams& canvas) {
  const LineartParams& p = o.params;
  return {{"size", canvas.width},
          {"yaw_degrees", canvas.framing.yaw_degrees},
          {"pitch_degrees", canvas.framing.pitch_degrees},
          {"light", o.light.empty() ? nlohmann::json("default") : nlohmann::json(o.light)},
          {"directional_light", o.directional},
          {"seed", o.seed},
          {"spacing", p.spacing},
          {"edge_length", p.edge_length},
          {"c_min", p.c_min},
          {"c_max", p.c_max},
          {"cross_hatches", p.cross_hatches},
          {"curvature_smooth", p.curvature_smooth},
          {"filter_sigma", p.filter_sigma},
          {"key_rib_every", p.key_rib_every},
          {"silhouette_width", p.silhouette_width},
          {"crease_degrees", p.crease_degrees},
          {"coherence_degrees", p.coherence_degrees},
          {"min_region", p.min_region},
          {"min_coherence", p.min_coherence},
          {"segments", o.segments.empty() ? nlohmann::json("automatic") : nlohmann::json(o.segments)},
          {"width_mm", o.width_mm},
          {"relief", o.relief},
          {"ridge_height", o.ridge_height},
          {"material", o.material},
          {"solid", o.solid}};
}

// The plotter plan of a drawing: visible black only, as pen passes, in pen order.
PenPlan plotter_plan(const std::vector<StrokePath>& visible, float pen_px) {
  return plan_pen_order(pen_passes(visible, pen_px));
}

// The engraving's parameters (the material's name is checked by its option).
EngravingParams engraving_params(const LineartOptions& o) {
  EngravingParams params;
  params.material = material_preset(parse_style(o.material));
  params.solid = o.solid;
  params.solid_params.width_mm = o.width_mm;
  return params;
}

// report.json's "relief": the ridges made and the engraving's files.
nlohmann::json relief_json(const RidgeReport& ridges, const EngravingFiles& files) {
  nlohmann::json report = files.report;
  report["pieces"] = ridges.pieces;
  report["ridges"] = ridges.ridges;
  report["skipped"] = ridges.skipped;
  report["holes"] = ridges.holes;
  report["vertices"] = ridges.vertices;
  report["triangles"] = ridges.triangles;
  report["height_ratio"] = ridges.height_ratio;
  report["ridge_height_max"] = ridges.height_max;
  report["meshing_ms"] = {{"outline", ridges.ms.outline}, {"triangulate", ridges.ms.triangulate},
                          {"spine", ridges.ms.spine},     {"inflate", ridges.ms.inflate},
                          {"smooth", ridges.ms.smooth},   {"wall", ridges.ms.wall}};
  report["files"] = files.names;
  return report;
}

PipelineParams pipeline_params(const LineartOptions& options) {
  PipelineParams pipeline;
  pipeline.seed = options.seed;
  CanvasParams& canvas = pipeline.canvas;
  options.camera.apply(canvas);
  canvas.directional_light = options.directional;
  if (!options.light.empty())
    canvas.light_position = glm::vec3(options.light[0], options.light[1], options.light[2]);
  if (options.directional && canvas.light_position && glm::length(*canvas.light_position) == 0.0f)
    throw UsageError("--light: a directional light needs a non-zero direction");
  return pipeline;
}

LineartParams lineart_params(const LineartOptions& options) {
  LineartParams params = options.params;
  params.cross_hatches = !options.no_cross_hatches;
  if (params.c_max < params.c_min) throw UsageError("--c-max must not be below --c-min");
  if (!options.segments.empty()) params.segments = read_segments_file(options.segments);
  validate(params);
  return params;
}

// The files the command wrote, for its closing line.
std::string written_names(const LineartOptions& options, const EngravingFiles& engraving) {
  std::string names = "lineart.svg,lineart.png,lic.png,segments.json,segments.png";
  if (options.pen_mm > 0.0f) names += ",plotter.svg";
  for (const std::string& name : engraving.names) names += "," + name;
  return names + ",report.json";
}

void run_lineart(const LineartOptions& options) {
  const Verbosity verbosity{options.common.quiet};
  Progress progress("lineart", progress_wanted(options.common.quiet));
  StageTimer timer([&progress](const std::string& stage) { progress.stage(stage); });
  const PipelineParams pipeline = pipeline_params(options);
  const LineartParams params = lineart_params(options);
  const EngravingParams engraving = options.relief ? engraving_params(options) : EngravingParams{};
  RidgeParams ridge_params;
  ridge_params.ridge_height = options.ridge_height;
  ridge_params.spacing = params.spacing;
  ridge_params.color = engraving.material.tint;
  validate(ridge_params);

  const LoadedMesh loaded = load_command_model(options.model, verbosity, timer);
  // The curvatures need the mesh only: they are computed beside the canvas render.
  double curvature_ms = 0.0;
  std::future<PrincipalCurvatures> curvature = std::async(std::launch::async, [&] {
    const Stopwatch clock;
    PrincipalCurvatures result = smoothed_curvatures(loaded.mesh, params.curvature_smooth);
    curvature_ms = clock.elapsed_ms();
    return result;
  });
  const PipelineResult run = run_command_pipeline(options.model, loaded.mesh, pipeline, Stage::canvas, timer);
  timer.begin("curvature_wait");
  const PrincipalCurvatures curvatures = curvature.get();
  const LineartResult art = render_lineart(loaded.mesh, run.canvas, params, options.seed, timer, &curvatures);
  const int width = art.drawing.width, height = art.drawing.height;
  // The LIC and segment pictures are encoded on a second thread while the drawing is rasterised.
  std::future<std::pair<std::vector<uint8_t>, std::vector<uint8_t>>> side_pictures =
      std::async(std::launch::async, [&art] {
        return std::pair{encode_png(grey8(art.lic)), encode_png(segments_image(art.segmentation))};
      });

  timer.begin("raster");
  const Image<uint8_t> picture = grey8(rasterize_drawing(art.drawing));
  timer.begin("svg");
  const std::string svg = svg_document(art.drawing, SvgParams{options.width_mm});
  std::vector<StrokePath> visible;
  if (options.pen_mm > 0.0f || options.relief) {
    timer.begin("visible_black");
    visible = visible_black(painted_strokes(art));
  }
  PenPlan plan;
  std::string plotter;
  const float mm_per_px = options.width_mm / float(width);
  if (options.pen_mm > 0.0f) {
    timer.begin("plotter");
    plan = plotter_plan(visible, options.pen_mm / mm_per_px);
    plotter = plotter_svg(plan, width, height, options.width_mm, options.pen_mm / mm_per_px);
  }
  Ridges ridges;
  if (options.relief) {
    timer.begin("ridges");
    ridges = engrave_ridges(visible, width, height, ridge_params);
  }
  timer.begin("write");
  StagedFolder folder(options.output);
  if (!plotter.empty()) write_file_atomic(folder.path() / "plotter.svg", plotter);
  write_file_atomic(folder.path() / "lineart.svg", svg);
  write_png(folder.path() / "lineart.png", picture);
  write_json(folder.path() / "segments.json", segments_json(art.segmentation, width, height));
  const auto [lic_png, segments_png] = side_pictures.get();
  write_file_atomic(folder.path() / "lic.png", lic_png);
  write_file_atomic(folder.path() / "segments.png", segments_png);
  EngravingFiles engraved;
  if (options.relief)
    engraved = write_engraving(folder.path(), std::move(ridges.meshes), {width, height}, engraving, timer);
  timer.end();
  nlohmann::json report = {
      {"model", options.model},
      {"load", load_report_json(loaded.report)},
      {"parameters", parameters_json(options, pipeline.canvas)},
      {"counts", lineart_counts_json(art.counts)},
      {"svg_bytes", svg.size()},
      {"plotter", plotter_report_json(plan, options.pen_mm, mm_per_px)},
      {"relief", options.relief ? relief_json(ridges.report, engraved) : nlohmann::json(nullptr)},
      {"peak_memory_mib", peak_memory_mib()}};
  report["timings_ms"] = timer.json();
  report["timings_ms"]["curvature"] = curvature_ms;  // beside the canvas, not part of the total
  write_json(folder.path() / "report.json", report);
  folder.publish();
  progress.finish();
  announce(options.common,
           "wrote " + options.output + "/{" + written_names(options, engraved) + "} (" +
               std::to_string(art.counts.regions) + " regions, " +
               std::to_string(art.counts.hatches + art.counts.cross_hatches + art.counts.silhouettes) +
               " strokes" + (options.relief ? ", " + std::to_string(ridges.report.ridges) + " ridges" : "") +
               ")");
}

void add_relief_options(CLI::App& cmd, LineartOptions& o) {
  CLI::Option* relief = cmd.add_flag(
      "--relief", o.relief,
      "Also write the engraving: the visible ink raised into ridges on a plate (height.png, normal.png, "
      "preview.png, relief.glb)");
  cmd.add_option("--ridge-height", o.ridge_height,
                 "Crest height of a ridge one hatch spacing wide, canvas widths; narrower ridges rise in "
                 "proportion (default 0.004)")
      ->check(finite_range(0.0001, 0.05))
      ->needs(relief);
  cmd.add_option("--material", o.material,
                 "Material of the engraving: clay, bronze or stone (default bronze)")
      ->check(CLI::IsMember({"clay", "bronze", "stone"}))
      ->needs(relief);
  cmd.add_flag("--solid", o.solid,
               "Also write relief_solid.glb: the engraving as a watertight print solid, "
               "--width-mm wide")
      ->needs(relief);
}

void add_hatching_options(CLI::App& cmd, LineartOptions& o) {
  LineartParams& p = o.params;
  cmd.add_option("--spacing", p.spacing, "Rib distance = stroke width, canvas widths (default 0.005)")
      ->check(finite_range(0.001, 0.1));
  cmd.add_option("--c-min", p.c_min, "Darkest hatch grey; cross hatches below it (default 0.3)")
      ->check(finite_range(0, 1));
  cmd.add_option("--c-max", p.c_max, "Lightest hatch grey (default 0.9)")->check(finite_range(0, 1));
  cmd.add_flag("--no-cross-hatches", o.no_cross_hatches, "Leave out the cross hatches");
  cmd.add_option("--curvature-smooth", p.curvature_smooth,
                 "Umbrella smoothing steps on a copy of the mesh before the curvature fit (default 3)")
      ->check(CLI::Range(0, 1000));
  cmd.add_option("--filter-sigma", p.filter_sigma,
                 "Gaussian filter of the direction fields, canvas widths (default 0.015)")
      ->check(finite_range(0, 0.1));
  cmd.add_option("--key-ribs", p.key_rib_every, "Automatic key-ribs every N ribs (default 8)")
      ->check(CLI::Range(1, 1000));
  cmd.add_option("--silhouette-width", p.silhouette_width,
                 "Mean silhouette stroke width, canvas widths (0 = none; default 0.0025)")
      ->check(finite_range(0, 0.05));
  cmd.add_option("--crease-angle", p.crease_degrees, "Normal angle that cuts regions, degrees (default 50)")
      ->check(finite_range(0, 180));
  cmd.add_option("--coherence-angle", p.coherence_degrees,
                 "Direction turn between neighbours that cuts regions, degrees (default 30)")
      ->check(finite_range(0, 90));
  cmd.add_option("--min-coherence", p.min_coherence,
                 "Backbones and ribs stay where the filtered directions agree at least this well, in [0, 1] "
                 "(default 0: anywhere)")
      ->check(finite_range(0, 1));
  cmd.add_option("--min-region", p.min_region,
                 "Regions smaller than (F x canvas width)^2 pixels join a neighbour (default 0.02)")
      ->check(finite_range(0, 1));
}

}  // namespace

void add_lineart_command(CLI::App& app) {
  auto options = std::make_shared<LineartOptions>();
  CLI::App* cmd = app.add_subcommand(
      "lineart",
      "Line-art hatching along the principal curvature directions (SVG, PNG, segments, report.json)");
  cmd->add_option("MODEL", options->model, "Mesh file (OBJ, PLY, OFF, STL, glTF, GLB)")->required();
  add_output_option(*cmd, options->output, true);
  add_camera_options(*cmd, options->camera);
  add_light_option(*cmd, "--light", options->light,
                   "View-space light position x,y,z (camera units; default: a key light above-left)", -1e6,
                   1e6);
  cmd->add_flag("--directional", options->directional, "Treat --light as a direction toward the light");
  cmd->add_option("--seed", options->seed, "Seed of the silhouettes' waves (a non-negative integer)");
  add_hatching_options(*cmd, *options);
  add_relief_options(*cmd, *options);
  cmd->add_option("--segments", options->segments,
                  "An edited segments.json to draw instead of the automatic one");
  cmd->add_option("--width-mm", options->width_mm,
                  "Printed width of lineart.svg (and of the relief solid), mm (default 200)")
      ->check(finite_range(1, 10000));
  cmd->add_option(
         "--plotter", options->pen_mm,
         "Also write plotter.svg for a pen this wide (mm): visible black only, as parallel pen passes, "
         "ordered for little pen-up travel")
      ->check(finite_range(0.05, 5));
  add_common_options(cmd, &options->common);
  cmd->callback([options] { run_lineart(*options); });
}

}  // namespace relievo
