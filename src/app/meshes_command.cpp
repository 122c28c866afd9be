// relievo meshes MODEL -o DIR [--style oil|clay|bronze|stone] [--seed N] [--size N] [--r-min PX]
//   [--r-max PX] [--k N] [--direction contour|gradient|curvature] [--angle DEG] [--window PX]
//   [--profile ellipse|poisson] [--samples N] [--smooth N] [--closing PX] [--height-ratio R]
//   [--threads N] [--quiet]
// Renders the model's canvas, makes its strokes and groups, and turns every group into a volumetric
// stroke mesh (outline → constrained Delaunay → spine → inflate → smooth). Writes:
//   strokes.ply  all stroke meshes in relief space (x right, y up, canvas width = 1, z up): binary PLY
//                with vertex normals and colours (linear RGB × 255, as save_mesh writes them) and a face
//                property `object` = the group each triangle belongs to
//   report.json  counts (groups, meshed, meshes, skipped by reason, vertices, triangles), height mean
//                and max (relief units), the parameters and per-stage timings.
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
#include "mesh/save.h"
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
          {"relief_ms",
           {{"outline", r.ms.outline},
            {"triangulate", r.ms.triangulate},
            {"spine", r.ms.spine},
            {"inflate", r.ms.inflate},
            {"smooth", r.ms.smooth},
            {"wall", r.ms.wall}}}};
}

void run_meshes(const MeshesOptions& o) {
  const Verbosity verbosity{o.common.quiet};
  Progress progress("meshes", progress_wanted(o.common.quiet));
  Stopwatch total, clock;
  const StrokedModel stroked = stroke_model(o.strokes, verbosity, &progress);
  const CanvasResult& canvas = stroked.canvas;
  const StrokeSet& set = stroked.strokes;
  clock.lap_ms();

  progress.stage("meshes");
  ReliefParams relief;
  relief.style = parse_style(o.style);
  relief.inflate.profile = o.profile == "poisson" ? Profile::poisson : Profile::ellipse;
  relief.inflate.profile_samples = o.samples;
  relief.inflate.height_ratio = o.height_ratio;
  relief.smooth.iterations = o.smooth;
  relief.outline.closing_radius_px = o.closing;
  relief.threads = o.threads;
  const MeshingResult meshing =
      build_stroke_meshes(set.strokes, set.groups, canvas.canvas.width, canvas.canvas.height, relief);
  const double meshes_ms = clock.lap_ms();
  if (meshing.meshes.empty())
    throw InputError(o.strokes.model,
                     "none of its " + std::to_string(set.groups.size()) + " stroke groups could be meshed");

  progress.stage("write");
  const std::filesystem::path dir(o.output);
  ensure_directory(dir);
  save_mesh(dir / "strokes.ply", combined(meshing.meshes));
  const double write_ms = clock.lap_ms();
  nlohmann::json report = report_json(o, relief, meshing.report);
  report["model"] = o.strokes.model;
  report["parameters"] = stroke_options_json(o.strokes);
  report["canvas"] = {{"width", canvas.canvas.width}, {"height", canvas.canvas.height}};
  report["strokes"] = {
      {"seeds", set.report.seeds}, {"strokes", set.report.strokes}, {"groups", set.report.groups}};
  report["timings_ms"] = {{"load", stroked.load_ms},     {"canvas", stroked.canvas_ms}, {"strokes", stroked.strokes_ms},
                          {"meshes", meshes_ms}, {"write", write_ms},   {"total", total.elapsed_ms()}};
  report["peak_memory_mib"] = peak_memory_mib();
  write_json(dir / "report.json", report);
  progress.finish();
  announce(o.common, "wrote " + (dir / "strokes.ply").string() + " and report.json (" +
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
  cmd->add_option("-o,--output", o->output, "Output folder (created when missing)")->required();
  cmd->add_option("--style", o->style, "Impasto oil, or a clay, bronze or stone relief (about 50x higher)")
      ->check(CLI::IsMember({"oil", "clay", "bronze", "stone"}))
      ->capture_default_str();
  cmd->add_option("--profile", o->profile,
                  "Inflation profile: quarter ellipse along spine-boundary edges, or "
                  "the square root of a Poisson solution")
      ->check(CLI::IsMember({"ellipse", "poisson"}))
      ->capture_default_str();
  cmd->add_option("--samples", o->samples, "Points inserted on each spine-to-boundary edge")
      ->check(CLI::Range(0, 32))
      ->capture_default_str();
  cmd->add_option("--smooth", o->smooth, "Umbrella smoothing passes")
      ->check(CLI::Range(0, 1000))
      ->capture_default_str();
  cmd->add_option("--closing", o->closing, "Disc radius of the outline's morphological closing, pixels")
      ->check(CLI::Range(0.0f, 64.0f))
      ->capture_default_str();
  cmd->add_option("--height-ratio", o->height_ratio,
                  "Spine height per unit of spine-to-outline distance; 0 = the "
                  "style's calibrated ratio")
      ->check(CLI::Range(0.0f, 1000.0f))
      ->capture_default_str();
  cmd->add_option("--threads", o->threads, "Worker threads; 0 = all cores (the output does not depend on it)")
      ->check(CLI::Range(0u, 256u))
      ->capture_default_str();
  add_common_options(cmd, &o->common);
  cmd->callback([o] { run_meshes(*o); });
}

}  // namespace relievo
