#include "view/scene.h"

#include <cmath>
#include <nlohmann/json.hpp>
#include <system_error>

#include "core/error.h"
#include "core/png.h"
#include "core/report.h"
#include "mesh/load.h"

namespace relievo::view {

namespace fs = std::filesystem;

namespace {

/// The first of several JSON paths ("a/b") present in the report, or null.
Image<Rgba8> rgba_of(const Image<Rgb8>& rgb) {
  Image<Rgba8> rgba(rgb.width, rgb.height);
  for (size_t i = 0; i < rgb.pixels.size(); ++i) rgba.pixels[i] = Rgba8(rgb.pixels[i], 255);
  return rgba;
}

const nlohmann::json* find(const nlohmann::json& report, std::initializer_list<const char*> paths) {
  for (const char* path : paths) {
    const nlohmann::json* node = &report;
    std::string rest = path;
    while (node != nullptr && !rest.empty()) {
      const size_t slash = rest.find('/');
      const std::string key = rest.substr(0, slash);
      rest = slash == std::string::npos ? std::string() : rest.substr(slash + 1);
      node = node->is_object() && node->contains(key) ? &(*node)[key] : nullptr;
    }
    if (node != nullptr && !node->is_null()) return node;
  }
  return nullptr;
}

std::optional<glm::vec3> read_vec3(const nlohmann::json* node) {
  if (node == nullptr || !node->is_array() || node->size() != 3) return std::nullopt;
  glm::vec3 v;
  for (int i = 0; i < 3; ++i) {
    if (!(*node)[size_t(i)].is_number()) return std::nullopt;
    v[i] = (*node)[size_t(i)].get<float>();
  }
  return v;
}

// The model, when the report names one that is still there (relative paths: to the folder, then cwd).
void load_report_model(const fs::path& folder, const nlohmann::json& report, Scene* scene) {
  if (const auto* model = find(report, {"model"}); model && model->is_string()) {
    fs::path path = model->get<std::string>();
    std::error_code error;
    if (path.is_relative() && fs::exists(folder / path, error)) path = folder / path;
    if (fs::is_regular_file(path, error)) {
      scene->model = load_mesh(path).mesh;
      scene->model_path = path;
    }
  }
}

Scene load_lineart(const fs::path& folder, const nlohmann::json& report) {
  Scene scene;
  load_report_model(folder, report, &scene);
  scene.lineart = load_lineart_folder(folder, report, scene.has_model() ? &scene.model : nullptr);
  scene.canvas_size = scene.lineart->size();
  return scene;
}

Scene load_folder(const fs::path& folder) {
  if (!fs::exists(folder / "report.json"))
    throw InputError(folder.string(), "not a generate or lineart output folder (no report.json)");
  const nlohmann::json report = read_json(folder / "report.json");
  if (is_lineart_report(report)) return load_lineart(folder, report);
  for (const char* name : {"height.png", "normal.png", "albedo.png"})
    if (!fs::exists(folder / name))
      throw InputError(folder.string(), std::string("not a generate output folder (no ") + name + ")");
  const nlohmann::json* scale = find(report, {"maps/height_scale", "bake/height_scale", "height_scale"});
  if (scale == nullptr || !scale->is_number() || !(scale->get<float>() > 0.0f) ||
      !std::isfinite(scale->get<float>()))
    throw InputError((folder / "report.json").string(), "no positive maps.height_scale");
  Scene scene;
  scene.relief =
      decode_relief_maps(read_png16(folder / "height.png"), scale->get<float>(),
                         read_png_rgba(folder / "normal.png"), read_png_rgba(folder / "albedo.png"));
  scene.canvas_size = {scene.relief.height.width, scene.relief.height.height};
  if (const auto* style = find(report, {"style"}); style && style->is_string()) {
    scene.style = style->get<std::string>();
    try {
      parse_style(scene.style);
    } catch (const UsageError& e) {
      throw InputError((folder / "report.json").string(), e.what());
    }
  }
  scene.light = read_vec3(find(report, {"preview/light_position"}));
  if (const nlohmann::json* parameters = find(report, {"parameters"})) try {
      const std::string source = (folder / "report.json").string() + ": parameters";
      Style style = scene.style.empty() ? Style::oil : parse_style(scene.style);
      config_style(*parameters, source, &style);
      scene.parameters = style_preset(style);
      apply_params_json(*parameters, source, &scene.parameters);
      resolve_lengths(&scene.parameters);  // the stage sizes at the job's canvas width, as generate has them
      scene.has_parameters = true;
      scene.style = std::string(style_name(style));
      scene.canvas_color = scene.parameters.compose.canvas_color;
    } catch (const UsageError& e) {  // a bad style name in the report is bad input, not a bad command line
      throw InputError((folder / "report.json").string(), e.what());
    }
  load_report_model(folder, report, &scene);
  return scene;
}

}  // namespace

glm::vec2 Scene::extent() const {
  if (has_relief()) return {1.0f, float(relief.height.height) / float(relief.height.width)};
  if (canvas_size.x > 0) return {1.0f, float(canvas_size.y) / float(canvas_size.x)};
  return {1.0f, 1.0f};
}

ReliefImages relief_images(const ReliefMaps& maps) {
  return decode_relief_maps(maps.height, maps.height_scale, rgba_of(maps.normal), rgba_of(maps.albedo));
}

ReliefImages decode_relief_maps(const Image<uint16_t>& height, float height_scale, const Image<Rgba8>& normal,
                                const Image<Rgba8>& albedo) {
  if (height.empty() || normal.width != height.width || normal.height != height.height ||
      albedo.width != height.width || albedo.height != height.height)
    throw InputError("relief maps", "height, normal and albedo maps are empty or differ in size");
  ReliefImages images;
  images.height = Image<float>(height.width, height.height);
  for (size_t i = 0; i < height.pixels.size(); ++i)
    images.height.pixels[i] = float(height.pixels[i]) / 65535.0f * height_scale;
  images.normal = normal;
  images.albedo = albedo;
  return images;
}

Scene load_scene(const fs::path& input) {
  std::error_code error;
  if (fs::is_directory(input, error)) return load_folder(input);
  if (!fs::exists(input, error)) throw InputError(input.string(), "no such file or folder");
  Scene scene;
  scene.model = load_mesh(input).mesh;
  scene.model_path = input;
  return scene;
}

}  // namespace relievo::view
