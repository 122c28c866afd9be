// relievo meshes MODEL -o DIR [--style oil|clay|bronze|stone] [--seed N] [--size N] [--yaw D] [--pitch D]
//   [--r-min PX] [--r-max PX] [--k N] [--direction contour|gradient|curvature] [--angle DEG] [--window PX]
//   [--profile ellipse|poisson] [--samples N] [--smooth N] [--closing PX] [--height-ratio R]
//   [--threads N] [--quiet]
// Renders the model's canvas, makes its strokes and groups, and turns every group into a volumetric
// stroke mesh (outline → constrained Delaunay → spine → inflate → smooth). Writes:
//   strokes.ply  all stroke meshes in relief space (x right, y up, canvas width = 1, z up): binary PLY
//                with vertex normals and colours (linear RGB × 255, as save_mesh writes them) and a face
//                property `object` = the group each triangle belongs to
//   report.json  counts (groups, meshed, meshes, skipped by reason, vertices, triangles), height mean
//                and max (relief units), the parameters, per-stage timings ("timings_ms") and the
//                meshing sub-stages summed over groups ("relief_timings_ms").
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "app/commands.h"
#include "app/stroke_options.h"
#include "canvas/render_canvas.h"
#include "core/error.h"
#include "core/file_io.h"
#include "core/progress.h"
#include "core/report.h"
#include "export/generate_params.h"
#include "mesh/save.h"
#include "pipeline/pipeline.h"
#include "pipeline/staged_folder.h"
#include "relief/build_meshes.h"
#include "relief/style.h"
#include "strokes/make_strokes.h"

namespace relievo {

namespace {

struct MeshesOptions {
  StrokeOptions strokes;
  std::string output;
  std::string style = "oil";
  std::string profile = "ellipse";
  int samples = InflateParams{}.profile_samples;
  int smooth = SmoothParams{}.iterations;
  float closing = OutlineParams{}.closing_radius_px;
  float height_ratio = 0.0f;
  unsigned threads = 0;
  CommonOptions common;
};

std::vector<std::string> profile_names() {
  std::vector<std::string> names;
  for (const auto& [name, value] : profile_choices()) names.push_back(name);
  return names;
}

// All stroke meshes as one Mesh; each face's object is its group (save_mesh writes it as `object`).
Mesh combined(const std::vector<StrokeMesh>& meshes) {
  Mesh out;
  size_t vertices = 0, triangles = 0;
  for (const StrokeMesh& m : meshes) vertices += m.positions.size(), triangles += m.triangles.size();
  out.positions.reserve(vertices);
  out.normals.reserve(vertices);
  out.colors.reserve(vertices);
  out.triangles.reserve(triangles);
  out.face_objects.reserve(triangles);
  for (const StrokeMesh& m : meshes) {
    const uint32_t base = uint32_t(out.positions.size());
    out.positions.insert(out.positions.end(), m.positions.begin(), m.positions.end());
    out.normals.insert(out.normals.end(), m.normals.begin(), m.normals.end());
    for (const glm::vec3& c : m.colors) out.colors.push_back(glm::vec4(c, 1.0f));
    for (const glm::uvec3& t : m.triangles) {
      out.triangles.push_back(t + glm::uvec3(base));
      out.face_objects.push_back(m.group);
    }
  }
  return out;
}

nlohmann::json report_json(const MeshesOptions& o, const ReliefParams& relief, const MeshingReport& r) {
  nlohmann::json skipped = nlohmann::json::object();
  for (const auto& [reason, count] : r.skipped) skipped[reason] = count;
  return {{"groups", r.groups},
          {"meshed", r.meshed},
          {"meshes", r.meshes},
          {"skipped", skipped},
          {"skipped_total", r.skipped_total()},
          {"vertices", r.vertices},
          {"triangles", r.triangles},
          {"spine_vertices", r.spine_vertices},
          {"outline_repairs", r.outline_repairs},
          {"fan_retreats", r.fan_retreats},
          {"edge_swaps", r.swaps},
          {"smoothing_held_back", r.smoothing_held_back},
          {"height", {{"mean", r.height_mean}, {"max", r.height_max}}},
          {"relief_parameters",
           {{"style", o.style},
            {"height_ratio", r.height_ratio},
            {"profile", o.profile},
            {"profile_samples", relief.inflate.profile_samples},
            {"smooth_iterations", relief.smooth.iterations},
            {"smooth_lambda", {relief.smooth.lambda.x, relief.smooth.lambda.y, relief.smooth.lambda.z}},
            {"closing_radius_px", relief.outline.closing_radius_px},
            {"prune", relief.spine.prune},
            {"edge_swaps", relief.spine.edge_swaps}}},
          {"relief_timings_ms",
           {{"outline", r.ms.outline},
            {"triangulate", r.ms.triangulate},
            {"spine", r.ms.spine},
            {"inflate", r.ms.inflate},
            {"smooth", r.ms.smooth},
            {"wall", r.ms.wall}}}};
}

// The pipeline's parameters: the style's preset with the stroke and relief options.
PipelineParams meshes_params(const MeshesOptions& o) {
  PipelineParams params;
  params.style = parse_style(o.style);
  apply_stroke_options(o.strokes, &params);
  ReliefParams& relief = params.relief;
  for (const auto& [name, value] : profile_choices())
    if (name == o.profile) relief.inflate.profile = value;
  relief.inflate.profile_samples = o.samples;
  relief.inflate.height_ratio = o.height_ratio;
  relief.smooth.iterations = o.smooth;
  relief.outline.closing_radius_px = o.closing;
  relief.threads = o.threads;
  return params;
}

void run_meshes(const MeshesOptions& o) {
  const Verbosity verbosity{o.common.quiet};
  Progress progress("meshes", progress_wanted(o.common.quiet));
  StageTimer timer([&progress](const std::string& stage) { progress.stage(stage); });
  const PipelineParams params = meshes_params(o);
  const LoadedMesh loaded = load_command_model(o.strokes.model, verbosity, timer);
  const PipelineResult run = run_command_pipeline(o.strokes.model, loaded.mesh, params, Stage::meshes, timer);
  const MeshingResult& meshing = run.meshing;
  const StrokeSet& set = run.strokes;
  if (meshing.meshes.empty())
    throw InputError(o.strokes.model,
                     "none of its " + std::to_string(set.groups.size()) + " stroke groups could be meshed");

  timer.begin("write");
  StagedFolder folder(o.output);
  save_mesh(folder.path() / "strokes.ply", combined(meshing.meshes));
  timer.end();
  nlohmann::json report = report_json(o, params.relief, meshing.report);
  report["model"] = o.strokes.model;
  report["parameters"] = stroke_options_json(o.strokes);
  report["canvas"] = {{"width", run.width}, {"height", run.height}};
  report["strokes"] = {
      {"seeds", set.report.seeds}, {"strokes", set.report.strokes}, {"groups", set.report.groups}};
  report["timings_ms"] = timer.json();
  report["peak_memory_mib"] = peak_memory_mib();
  write_json(folder.path() / "report.json", report);
  folder.publish();
  progress.finish();
  announce(o.common, "wrote " + folder.final_path("strokes.ply").string() + " and report.json (" +
                         std::to_string(meshing.report.meshes) + " stroke meshes from " +
                         std::to_string(meshing.report.groups) + " groups, " +
                         std::to_string(meshing.report.skipped_total()) + " skipped)");
}

}  // namespace

void add_meshes_command(CLI::App& app) {
  auto o = std::make_shared<MeshesOptions>();
  CLI::App* cmd = app.add_subcommand("meshes",
                                     "Turn a model's stroke groups into volumetric stroke meshes; write "
                                     "strokes.ply (relief space) and report.json");
  add_stroke_options(cmd, &o->strokes);
  add_output_option(*cmd, o->output, true);
  add_style_option(*cmd, o->style, "Impasto oil, or a relief about 50x higher")->capture_default_str();
  cmd->add_option("--profile", o->profile,
                  "Inflation profile: quarter ellipse along spine-boundary edges, or "
                  "the square root of a Poisson solution")
      ->check(CLI::IsMember(profile_names()))
      ->capture_default_str();
  cmd->add_option("--samples", o->samples, "Points inserted on each spine-to-boundary edge")
      ->check(finite_range(0, 32))
      ->capture_default_str();
  cmd->add_option("--smooth", o->smooth, "Umbrella smoothing passes")
      ->check(finite_range(0, 1000))
      ->capture_default_str();
  cmd->add_option("--closing", o->closing, "Disc radius of the outline's morphological closing, pixels")
      ->check(finite_range(0, 64))
      ->capture_default_str();
  cmd->add_option("--height-ratio", o->height_ratio,
                  "Spine height per unit of spine-to-outline distance; 0 = the "
                  "style's calibrated ratio")
      ->check(finite_range(0, 1000))
      ->capture_default_str();
  cmd->add_option("--threads", o->threads, "Worker threads; 0 = all cores (the output does not depend on it)")
      ->check(finite_range(0, 256))
      ->capture_default_str();
  add_common_options(cmd, &o->common);
  cmd->callback([o] { run_meshes(*o); });
}

}  // namespace relievo
