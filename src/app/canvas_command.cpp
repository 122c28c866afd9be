// relievo canvas MODEL -o DIR [--size N] [--yaw D] [--pitch D] [--light X,Y,Z] [--directional]
//                [--albedo auto|texture|vertex|base] [--base-color R,G,B] [--quiet]:
// renders the CPU G-buffer of a model and writes its layers as PNG images plus report.json.
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "app/commands.h"
#include "app/shared_options.h"
#include "app/stroke_options.h"
#include "canvas/layer_images.h"
#include "canvas/render_canvas.h"
#include "core/error.h"
#include "core/file_io.h"
#include "core/parallel.h"
#include "core/png.h"
#include "core/progress.h"
#include "core/report.h"
#include "export/generate_params.h"
#include "mesh/load.h"
#include "pipeline/pipeline.h"
#include "pipeline/staged_folder.h"

namespace relievo {

namespace {

struct CanvasOptions {
  std::string model;
  std::string output;
  CameraOptions camera;
  std::vector<float> light;  ///< x,y,z when given
  bool directional = false;
  AlbedoOptions albedo;
  CommonOptions common;
};

std::string albedo_name(AlbedoSource source) {
  for (const auto& [name, value] : albedo_choices())
    if (value == source) return name;
  return "?";
}

// The layers as PNG files in `dir`; the depth and distance encodings' scales are returned for the report.
struct LayerScales {
  float nearest = 0.0f, farthest = 0.0f, distance_scale = 1.0f;
};

LayerScales write_layers(const Canvas& canvas, const std::filesystem::path& dir) {
  LayerScales scales;
  const std::vector<std::pair<std::string, std::function<void(const std::filesystem::path&)>>> layers = {
      {"shade.png", [&](const std::filesystem::path& p) { write_png(p, srgb_image(canvas.shade)); }},
      {"albedo.png", [&](const std::filesystem::path& p) { write_png(p, srgb_image(canvas.albedo)); }},
      {"target.png", [&](const std::filesystem::path& p) { write_png(p, srgb_image(canvas.target)); }},
      {"normal.png", [&](const std::filesystem::path& p) { write_png(p, normal_image(canvas)); }},
      {"depth.png",
       [&](const std::filesystem::path& p) {
         write_png16(p, depth_image(canvas, &scales.nearest, &scales.farthest));
       }},
      {"detail.png", [&](const std::filesystem::path& p) { write_png(p, detail_image(canvas)); }},
      {"silhouette_distance.png",
       [&](const std::filesystem::path& p) { write_png(p, distance_image(canvas, &scales.distance_scale)); }},
      {"tangent.png", [&](const std::filesystem::path& p) { write_png(p, tangent_image(canvas)); }},
  };
  // The layers are independent files (PNG encoding is most of the time): one per core at a time.
  parallel_for(layers.size(), 0, [&](size_t i) { layers[i].second(dir / layers[i].first); });
  return scales;
}

void run_canvas(const CanvasOptions& options) {
  const Verbosity verbosity{options.common.quiet};
  Progress progress("canvas", progress_wanted(options.common.quiet));
  StageTimer timer([&progress](const std::string& stage) { progress.stage(stage); });
  PipelineParams pipeline;
  CanvasParams& params = pipeline.canvas;
  options.camera.apply(params);
  options.albedo.apply(params);
  params.directional_light = options.directional;
  if (!options.light.empty())
    params.light_position = glm::vec3(options.light[0], options.light[1], options.light[2]);
  if (options.directional && params.light_position && glm::length(*params.light_position) == 0.0f)
    throw UsageError("--light: a directional light needs a non-zero direction");

  const LoadedMesh loaded = load_command_model(options.model, verbosity, timer);
  const PipelineResult run = run_command_pipeline(options.model, loaded.mesh, pipeline, Stage::canvas, timer);
  const CanvasResult& result = run.canvas;

  timer.begin("write");
  StagedFolder folder(options.output);
  const LayerScales scales = write_layers(result.canvas, folder.path());
  progress.update(1.0);
  timer.end();

  const CanvasReport& r = result.report;
  const Camera& camera = result.camera;
  nlohmann::json report = {
      {"model", options.model},
      {"load", load_report_json(loaded.report)},
      {"parameters",
       {{"size", params.width},
        {"yaw_degrees", params.framing.yaw_degrees},
        {"pitch_degrees", params.framing.pitch_degrees},
        {"light", params.light_position ? vec3_json(*params.light_position) : nlohmann::json("default")},
        {"directional_light", params.directional_light},
        {"albedo", albedo_name(params.albedo_source)},
        {"base_color", vec3_json(params.base_color)},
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
        {"depth_png_nearest", scales.nearest},
        {"depth_png_farthest", scales.farthest},
        {"silhouette_distance_png_scale_pixels", scales.distance_scale}}},
      {"peak_memory_mib", peak_memory_mib()}};
  timer.add("raster", r.raster_ms);
  timer.add("appearance", r.appearance_ms);
  timer.add("distance", r.distance_ms);
  report["timings_ms"] = timer.json();
  write_json(folder.path() / "report.json", report);
  folder.publish();
  progress.finish();
  announce(options.common, "wrote " + options.output +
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
  add_output_option(*cmd, options->output, true);
  add_camera_options(*cmd, options->camera);
  add_light_option(*cmd, "--light", options->light,
                   "View-space light position x,y,z (camera units; default: a key light above-left)", -1e6,
                   1e6);
  cmd->add_flag("--directional", options->directional, "Treat --light as a direction toward the light");
  add_albedo_options(*cmd, options->albedo, "the albedo and target layers");
  add_common_options(cmd, &options->common);
  cmd->callback([options] { run_canvas(*options); });
}

}  // namespace relievo
