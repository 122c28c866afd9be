// relievo canvas MODEL -o DIR [--size N] [--yaw D] [--pitch D] [--light X,Y,Z] [--directional] [--quiet]:
// renders the CPU G-buffer of a model and writes its layers as PNG images plus report.json.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "app/commands.h"
#include "canvas/layer_images.h"
#include "canvas/render_canvas.h"
#include "core/error.h"
#include "core/file_io.h"
#include "core/parallel.h"
#include "core/png.h"
#include "core/progress.h"
#include "core/report.h"
#include "mesh/load.h"

namespace relievo {

namespace {

struct CanvasOptions {
  std::string model;
  std::string output;
  int size = 1024;
  float yaw = 30.0f;
  float pitch = 15.0f;
  std::string light;
  bool directional = false;
  CommonOptions common;
};

// "x,y,z" → three finite floats.
glm::vec3 parse_light(const std::string& text) {
  std::vector<float> values;
  std::stringstream stream(text);
  std::string part;
  while (std::getline(stream, part, ',')) {
    char* end = nullptr;
    const float v = std::strtof(part.c_str(), &end);
    if (part.empty() || end != part.c_str() + part.size() || !std::isfinite(v))
      throw UsageError("--light: expected three numbers x,y,z, got '" + text + "'");
    values.push_back(v);
  }
  if (values.size() != 3) throw UsageError("--light: expected three numbers x,y,z, got '" + text + "'");
  return {values[0], values[1], values[2]};
}

nlohmann::json vec3_json(glm::vec3 v) {
  return nlohmann::json::array({v.x, v.y, v.z});
}

void run_canvas(const CanvasOptions& options) {
  const Verbosity verbosity{options.common.quiet};
  Progress progress("canvas", progress_wanted(options.common.quiet));
  Stopwatch total, clock;
  CanvasParams params;
  params.width = options.size;
  params.framing.yaw_degrees = options.yaw;
  params.framing.pitch_degrees = options.pitch;
  params.directional_light = options.directional;
  if (!options.light.empty()) params.light_position = parse_light(options.light);
  if (options.directional && params.light_position && glm::length(*params.light_position) == 0.0f)
    throw UsageError("--light: a directional light needs a non-zero direction");

  progress.stage("load");
  const LoadedMesh loaded = load_mesh(options.model);
  if (!loaded.report.had_colors) warn(verbosity, missing_colors_warning(options.model));
  for (const std::string& warning : loaded.report.warnings) warn(verbosity, options.model + ": " + warning);
  const double load_ms = clock.lap_ms();

  progress.stage("rasterize");
  CanvasResult result;
  try {
    result = render_canvas(loaded.mesh, params);
  } catch (const InputError& e) {
    throw InputError(options.model, e.what());
  }
  const double render_ms = clock.lap_ms();

  progress.stage("write");
  const std::filesystem::path dir(options.output);
  ensure_directory(dir);
  const Canvas& canvas = result.canvas;
  float nearest = 0.0f, farthest = 0.0f, distance_scale = 1.0f;
  const std::vector<std::pair<std::string, std::function<void(const std::filesystem::path&)>>> layers = {
      {"shade.png", [&](const std::filesystem::path& p) { write_png(p, srgb_image(canvas.shade)); }},
      {"albedo.png", [&](const std::filesystem::path& p) { write_png(p, srgb_image(canvas.albedo)); }},
      {"target.png", [&](const std::filesystem::path& p) { write_png(p, srgb_image(canvas.target)); }},
      {"normal.png", [&](const std::filesystem::path& p) { write_png(p, normal_image(canvas)); }},
      {"depth.png",
       [&](const std::filesystem::path& p) { write_png16(p, depth_image(canvas, &nearest, &farthest)); }},
      {"detail.png", [&](const std::filesystem::path& p) { write_png(p, detail_image(canvas)); }},
      {"silhouette_distance.png",
       [&](const std::filesystem::path& p) { write_png(p, distance_image(canvas, &distance_scale)); }},
      {"tangent.png", [&](const std::filesystem::path& p) { write_png(p, tangent_image(canvas)); }},
  };
  // The layers are independent files (PNG encoding is most of the time): one per core at a time.
  parallel_for(layers.size(), 0, [&](size_t i) { layers[i].second(dir / layers[i].first); });
  progress.update(1.0);
  const double write_ms = clock.lap_ms();

  const CanvasReport& r = result.report;
  const Camera& camera = result.camera;
  nlohmann::json report = {
      {"model", options.model},
      {"load", load_report_json(loaded.report)},
      {"parameters",
       {{"size", options.size},
        {"yaw_degrees", options.yaw},
        {"pitch_degrees", options.pitch},
        {"light", params.light_position ? vec3_json(*params.light_position) : nlohmann::json("default")},
        {"directional_light", params.directional_light},
        {"ambient", params.ambient},
        {"diffuse", params.diffuse},
        {"cull_back_faces", params.cull_back_faces},
        {"depth_discontinuity", params.depth_discontinuity}}},
      {"camera",
       {{"eye", vec3_json(camera.eye)},
        {"target", vec3_json(camera.target)},
        {"up", vec3_json(camera.up)},
        {"fov_y_degrees", camera.fov_y_degrees},
        {"near_plane", camera.near_plane},
        {"far_plane", camera.far_plane},
        {"width", camera.width},
        {"height", camera.height}}},
      {"counts",
       {{"covered_pixels", r.covered_pixels},
        {"silhouette_pixels", r.silhouette_pixels},
        {"triangles_drawn", r.triangles_drawn},
        {"triangles_culled", r.triangles_culled},
        {"triangles_clipped", r.triangles_clipped}}},
      {"images",
       {{"colour", "shade.png, albedo.png and target.png are sRGB-encoded from the linear layers"},
        {"depth_png_nearest", nearest},
        {"depth_png_farthest", farthest},
        {"silhouette_distance_png_scale_pixels", distance_scale}}},
      {"timings_ms",
       {{"load", load_ms},
        {"render", render_ms},
        {"raster", r.raster_ms},
        {"appearance", r.appearance_ms},
        {"distance", r.distance_ms},
        {"write", write_ms},
        {"total", total.elapsed_ms()}}},
      {"peak_memory_mib", peak_memory_mib()}};
  write_json(dir / "report.json", report);
  progress.finish();
  announce(options.common, "wrote " + dir.string() +
                               "/{shade,albedo,target,normal,depth,detail,silhouette_distance,tangent}.png"
                               " and report.json (" +
                               std::to_string(r.covered_pixels) + " pixels covered)");
}

}  // namespace

void add_canvas_command(CLI::App& app) {
  auto options = std::make_shared<CanvasOptions>();
  CLI::App* cmd = app.add_subcommand("canvas",
                                     "Render a model's G-buffer (shade, albedo, target, normal, depth, detail, "
                                     "silhouette distance, tangent) as PNG layers and report.json");
  cmd->add_option("MODEL", options->model, "Mesh file (OBJ, PLY, OFF, STL, glTF, GLB)")->required();
  cmd->add_option("-o,--output", options->output, "Output folder")->required();
  cmd->add_option("--size", options->size, "Canvas width and height in pixels")->check(CLI::Range(16, 8192));
  cmd->add_option("--yaw", options->yaw, "Camera rotation about the model's up axis, degrees")
      ->check(CLI::Range(-3600.0f, 3600.0f));
  cmd->add_option("--pitch", options->pitch, "Camera elevation, degrees in [-89, 89]")
      ->check(CLI::Range(-89.0f, 89.0f));
  cmd->add_option("--light", options->light,
                  "View-space light position x,y,z (camera units; default: a key light above-left)");
  cmd->add_flag("--directional", options->directional, "Treat --light as a direction toward the light");
  add_common_options(cmd, &options->common);
  cmd->callback([options] { run_canvas(*options); });
}

}  // namespace relievo
