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
#include "canvas/render_canvas.h"
#include "core/error.h"
#include "core/file_io.h"
#include "core/progress.h"
#include "core/report.h"
#include "mesh/curvature.h"
#include "mesh/load.h"
#include "mesh/save.h"
#include "relief/build_meshes.h"
#include "relief/style.h"
#include "strokes/make_strokes.h"

namespace relievo {

namespace {

struct MeshesOptions {
  std::string model;
  std::string output;
  std::string style = "oil";
  uint64_t seed = 1;
  int size = 1024;
  float r_min = SamplerParams{}.r_min;
  float r_max = SamplerParams{}.r_max;
  int k = SamplerParams{}.k;
  std::string direction = "contour";
  float angle = MergeParams{}.angle_threshold;
  float window = MergeParams{}.window_length;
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
  if (o.r_max < o.r_min) throw UsageError("--r-max must be at least --r-min");
  const Verbosity verbosity{o.common.quiet};
  Progress progress("meshes", progress_wanted(o.common.quiet));
  Stopwatch total, clock;

  progress.stage("load");
  const LoadedMesh loaded = load_mesh(o.model);
  if (!loaded.report.had_colors) warn(verbosity, missing_colors_warning(o.model));
  for (const std::string& warning : loaded.report.warnings) warn(verbosity, o.model + ": " + warning);
  const double load_ms = clock.lap_ms();

  StrokeParams strokes_params;
  strokes_params.seed = o.seed;
  strokes_params.sampler.r_min = o.r_min;
  strokes_params.sampler.r_max = o.r_max;
  strokes_params.sampler.k = o.k;
  strokes_params.shape.direction = o.direction == "gradient"    ? DirectionSource::gradient
                                   : o.direction == "curvature" ? DirectionSource::curvature
                                                                : DirectionSource::contour;
  strokes_params.merge.angle_threshold = o.angle;
  strokes_params.merge.window_length = o.window;
  CanvasParams canvas_params;
  canvas_params.width = o.size;
  std::vector<glm::vec3> directions;
  if (strokes_params.shape.direction == DirectionSource::curvature) {
    progress.stage("curvature");
    directions = principal_directions(loaded.mesh);
    canvas_params.principal_directions = &directions;
  }
  progress.stage("rasterize");
  CanvasResult canvas;
  try {
    canvas = render_canvas(loaded.mesh, canvas_params);
  } catch (const InputError& e) {
    throw InputError(o.model, e.what());
  }
  const double canvas_ms = clock.lap_ms();
  progress.stage("strokes");
  const StrokeSet set = make_strokes(canvas.canvas, strokes_params);
  const double strokes_ms = clock.lap_ms();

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
    throw InputError(o.model,
                     "none of its " + std::to_string(set.groups.size()) + " stroke groups could be meshed");

  progress.stage("write");
  const std::filesystem::path dir(o.output);
  ensure_directory(dir);
  save_mesh(dir / "strokes.ply", combined(meshing.meshes));
  const double write_ms = clock.lap_ms();
  nlohmann::json report = report_json(o, relief, meshing.report);
  report["model"] = o.model;
  report["parameters"] = {{"seed", o.seed},
                          {"size", o.size},
                          {"r_min", o.r_min},
                          {"r_max", o.r_max},
                          {"k", o.k},
                          {"direction", o.direction},
                          {"angle_threshold_degrees", o.angle},
                          {"window_length", o.window}};
  report["canvas"] = {{"width", canvas.canvas.width}, {"height", canvas.canvas.height}};
  report["strokes"] = {
      {"seeds", set.report.seeds}, {"strokes", set.report.strokes}, {"groups", set.report.groups}};
  report["timings_ms"] = {{"load", load_ms},     {"canvas", canvas_ms}, {"strokes", strokes_ms},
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
  cmd->add_option("MODEL", o->model, "Vertex-painted model (OBJ, PLY, OFF, STL, glTF, GLB)")->required();
  cmd->add_option("-o,--output", o->output, "Output folder (created when missing)")->required();
  cmd->add_option("--style", o->style, "Impasto oil, or a clay, bronze or stone relief (about 50x higher)")
      ->check(CLI::IsMember({"oil", "clay", "bronze", "stone"}))
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "Seed of every random choice")->capture_default_str();
  cmd->add_option("--size", o->size, "Canvas width and height, pixels")
      ->check(CLI::Range(16, 8192))
      ->capture_default_str();
  cmd->add_option("--r-min", o->r_min, "Poisson radius where red = 1 (dense), pixels")
      ->check(CLI::Range(0.5f, 512.0f))
      ->capture_default_str();
  cmd->add_option("--r-max", o->r_max, "Poisson radius where red = 0 (sparse), pixels, >= --r-min")
      ->check(CLI::Range(0.5f, 512.0f))
      ->capture_default_str();
  cmd->add_option("--k", o->k, "Candidates per active sample")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd->add_option("--direction", o->direction,
                  "Stroke direction: contour tangent, image gradient or curvature")
      ->check(CLI::IsMember({"contour", "gradient", "curvature"}))
      ->capture_default_str();
  cmd->add_option("--angle", o->angle, "Merge angle threshold, degrees")
      ->check(CLI::Range(0.0f, 90.0f))
      ->capture_default_str();
  cmd->add_option("--window", o->window, "Merge window length, pixels (sides in the golden ratio)")
      ->check(CLI::Range(0.5f, 4096.0f))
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
