#include "view/lineart_scene.h"

#include <map>
#include <system_error>

#include "core/error.h"
#include "core/png.h"
#include "pipeline/pipeline.h"
#include "vector/polygon_raster.h"
#include "view/regenerate_worker.h"

namespace relievo::view {

namespace fs = std::filesystem;

namespace {

// Reads the members of a report's parameters that are there, checking their types.
class ParameterReader {
 public:
  ParameterReader(const nlohmann::json& parameters, const std::string& source)
      : parameters_(parameters), source_(source) {}

  template <class T>
  void read(const char* key, T* value) const {
    if (!parameters_.contains(key)) return;
    const nlohmann::json& v = parameters_[key];
    const bool fits = std::is_same_v<T, bool> ? v.is_boolean()
                      : std::is_integral_v<T> ? v.is_number_integer() && v.get<int64_t>() >= 0
                                              : v.is_number();
    if (!fits) throw InputError(source_, std::string("parameters.") + key + " has the wrong type");
    *value = v.get<T>();
  }

 private:
  const nlohmann::json& parameters_;
  const std::string& source_;
};

glm::vec3 light_of(const nlohmann::json& light, const std::string& source) {
  if (!light.is_array() || light.size() != 3 || !light[0].is_number() || !light[1].is_number() ||
      !light[2].is_number())
    throw InputError(source, "parameters.light is neither \"default\" nor [x, y, z]");
  return {light[0].get<float>(), light[1].get<float>(), light[2].get<float>()};
}

Image<float> grey_of(const Image<Rgba8>& image) {
  Image<float> grey(image.width, image.height, 1.0f);
  for (size_t i = 0; i < image.pixels.size(); ++i) grey.pixels[i] = float(image.pixels[i].r) / 255.0f;
  return grey;
}

// Where each stage starts on the progress bar.
float stage_fraction(const std::string& stage) {
  static const std::map<std::string, float> kFractions = {
      {"canvas", 0.02f},      {"curvature", 0.15f}, {"frame_buffer", 0.2f}, {"filter", 0.3f},
      {"silhouettes", 0.45f}, {"lic", 0.5f},        {"segments", 0.65f},    {"fishbones", 0.7f},
      {"tone", 0.85f},        {"raster", 0.9f}};
  const auto it = kFractions.find(stage);
  return it == kFractions.end() ? 0.0f : it->second;
}

}  // namespace

LineartSettings interactive_lineart_settings() {
  LineartSettings settings;
  settings.pipeline.canvas.width = 512;
  settings.pipeline.canvas.height = 0;
  return settings;
}

bool is_lineart_report(const nlohmann::json& report) {
  return report.is_object() && report.contains("parameters") && report["parameters"].is_object() &&
         report["parameters"].contains("spacing") && report["parameters"].contains("c_min");
}

LineartSettings lineart_settings_json(const nlohmann::json& parameters, const std::string& source) {
  LineartSettings s = interactive_lineart_settings();
  if (!parameters.is_object()) throw InputError(source, "parameters is not an object");
  const ParameterReader in(parameters, source);
  CanvasParams& canvas = s.pipeline.canvas;
  in.read("size", &canvas.width);
  if (canvas.width < 16 || canvas.width > 8192)
    throw InputError(source, "parameters.size must lie in [16, 8192]");
  in.read("yaw_degrees", &canvas.framing.yaw_degrees);
  in.read("pitch_degrees", &canvas.framing.pitch_degrees);
  if (!(std::abs(canvas.framing.yaw_degrees) <= 3600.0f && std::abs(canvas.framing.pitch_degrees) <= 89.0f))
    throw InputError(source, "parameters.yaw_degrees / pitch_degrees out of range");
  in.read("directional_light", &canvas.directional_light);
  if (parameters.contains("light") && parameters["light"] != "default")
    canvas.light_position = light_of(parameters["light"], source);
  in.read("seed", &s.pipeline.seed);
  LineartParams& p = s.params;
  in.read("spacing", &p.spacing);
  in.read("edge_length", &p.edge_length);
  in.read("c_min", &p.c_min);
  in.read("c_max", &p.c_max);
  in.read("cross_hatches", &p.cross_hatches);
  in.read("curvature_smooth", &p.curvature_smooth);
  in.read("filter_sigma", &p.filter_sigma);
  in.read("key_rib_every", &p.key_rib_every);
  in.read("silhouette_width", &p.silhouette_width);
  in.read("crease_degrees", &p.crease_degrees);
  in.read("coherence_degrees", &p.coherence_degrees);
  in.read("min_region", &p.min_region);
  in.read("min_coherence", &p.min_coherence);
  try {
    validate(p);
  } catch (const InputError& e) {
    throw InputError(source, e.what());
  }
  return s;
}

LineartScene load_lineart_folder(const fs::path& folder, const nlohmann::json& report, const Mesh* model) {
  for (const char* name : {"lineart.png", "segments.json"})
    if (!fs::exists(folder / name))
      throw InputError(folder.string(), std::string("not a lineart output folder (no ") + name + ")");
  LineartScene scene;
  scene.folder = folder;
  scene.settings = lineart_settings_json(report["parameters"], (folder / "report.json").string());
  scene.drawing = grey_of(read_png_rgba(folder / "lineart.png"));
  std::error_code error;
  if (fs::is_regular_file(folder / "lic.png", error)) scene.lic = grey_of(read_png_rgba(folder / "lic.png"));
  const SegmentsFile segments = read_segments_file(folder / "segments.json");
  const glm::ivec2 size = scene.size();
  if (segments.width != size.x || segments.height != size.y ||
      (!scene.lic.empty() && scene.lic.width != size.x) || (!scene.lic.empty() && scene.lic.height != size.y))
    throw InputError(folder.string(), "lineart.png, lic.png and segments.json differ in size");
  scene.object_id = Image<int32_t>(size.x, size.y, 0);
  if (model != nullptr) {
    const PipelineResult run = run_pipeline(*model, scene.settings.pipeline, {.until = Stage::canvas});
    if (run.width != size.x || run.height != size.y)
      throw InputError(folder.string(), "the model's canvas is not the drawing's size");
    scene.object_id = run.canvas.canvas.object_id;
  }
  scene.segmentation.regions = segments.regions;
  scene.segmentation.labels = polygon_labels(segments.regions, scene.object_id);
  count_areas(&scene.segmentation);
  scene.counts.regions = segments.regions.size();
  return scene;
}

LineartScene regenerate_lineart(const Mesh& model, const LineartSettings& settings,
                                const std::optional<SegmentsFile>& segments, JobProgress& progress) {
  StageTimer timer([&progress](const std::string& stage) { progress.stage(stage, stage_fraction(stage)); });
  const PipelineResult run =
      run_pipeline(model, settings.pipeline, {.until = Stage::canvas, .timer = &timer});
  LineartParams params = settings.params;
  params.segments = segments;
  LineartResult art = render_lineart(model, run.canvas, params, settings.pipeline.seed, timer);
  timer.begin("raster");
  LineartScene scene;
  scene.drawing = rasterize_drawing(art.drawing);
  scene.lic = std::move(art.lic);
  scene.object_id = run.canvas.canvas.object_id;
  scene.segmentation = std::move(art.segmentation);
  // Hit tests and edits use the labels the polygons give, as segments.json reads back.
  scene.segmentation.labels = polygon_labels(scene.segmentation.regions, scene.object_id);
  count_areas(&scene.segmentation);
  for (const Fishbone& fishbone : art.fishbones) scene.backbones.push_back(fishbone.backbone);
  scene.settings = settings;
  scene.counts = art.counts;
  timer.end();
  progress.stage("done", 1.0f);
  return scene;
}

bool same_canvas(const LineartSettings& a, const LineartSettings& b) {
  const CanvasParams &p = a.pipeline.canvas, &q = b.pipeline.canvas;
  return p.width == q.width && p.height == q.height && p.framing.yaw_degrees == q.framing.yaw_degrees &&
         p.framing.pitch_degrees == q.framing.pitch_degrees &&
         p.framing.fov_y_degrees == q.framing.fov_y_degrees && p.framing.margin == q.framing.margin;
}

}  // namespace relievo::view
