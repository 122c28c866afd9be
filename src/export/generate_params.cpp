#include "export/generate_params.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <string_view>
#include <type_traits>
#include <vector>

#include "core/error.h"

static_assert(std::is_same_v<size_t, uint64_t>, "size_t parameters are read and written as uint64_t");

namespace relievo {
namespace {

using nlohmann::json;

// A float as the shortest decimal that reads back as the same float, so "0.3" prints as 0.3.
double tidy(float value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.7g", double(value));
  return std::strtod(text, nullptr);
}

template <class E>
struct EnumNames {
  std::vector<std::pair<E, std::string_view>> names;
};

const EnumNames<Profile> kProfiles{{{Profile::ellipse, "ellipse"}, {Profile::poisson, "poisson"}}};
const EnumNames<FootprintShape> kShapes{
    {{FootprintShape::capsule, "capsule"}, {FootprintShape::ellipse, "ellipse"}}};
const EnumNames<DirectionSource> kDirections{{{DirectionSource::contour, "contour"},
                                              {DirectionSource::gradient, "gradient"},
                                              {DirectionSource::curvature, "curvature"}}};
const EnumNames<AlbedoSource> kAlbedos{{{AlbedoSource::vertex, "vertex"}, {AlbedoSource::base, "base"}}};
const EnumNames<FormMode> kFormModes{{{FormMode::none, "none"}, {FormMode::depth, "depth"}}};
const EnumNames<ColorSource> kColors{{{ColorSource::shade, "shade"}, {ColorSource::albedo, "albedo"}}};

// Writes every visited field into a JSON object tree.
class Writer {
 public:
  json result = json::object();

  template <class Body>
  void section(const char* key, Body&& body) {
    json* parent = current_;
    json& child = (*current_)[key] = json::object();
    current_ = &child;
    body();
    current_ = parent;
  }
  void field(const char* key, float& v) { (*current_)[key] = tidy(v); }
  void field(const char* key, int& v) { (*current_)[key] = v; }
  void field(const char* key, unsigned& v) { (*current_)[key] = v; }
  void field(const char* key, uint64_t& v) { (*current_)[key] = v; }
  void field(const char* key, bool& v) { (*current_)[key] = v; }

  void field(const char* key, glm::vec3& v) { (*current_)[key] = {tidy(v.x), tidy(v.y), tidy(v.z)}; }
  template <class E>
  void choice(const char* key, E& v, const EnumNames<E>& names) {
    for (const auto& [value, name] : names.names)
      if (value == v) (*current_)[key] = std::string(name);
  }

 private:
  json* current_ = &result;
};

// Reads the fields present in a JSON object tree; rejects unknown keys and wrong types.
class Reader {
 public:
  Reader(const json& root, std::string source) : source_(std::move(source)) {
    if (!root.is_object()) throw InputError(source_, "expected a JSON object of parameters");
    frames_.push_back({&root, "", {}});
  }

  template <class Body>
  void section(const char* key, Body&& body) {
    Frame& frame = frames_.back();
    frame.known.insert(key);
    const auto it = frame.object->find(key);
    if (it == frame.object->end()) return;
    if (!it->is_object()) fail(key, "expected an object");
    frames_.push_back({&*it, frame.path + key + ".", {}});
    body();
    finish_frame();
  }
  void field(const char* key, float& v) {
    if (const json* j = find(key)) {
      if (!j->is_number()) fail(key, "expected a number");
      v = j->get<float>();
    }
  }
  void field(const char* key, int& v) {
    if (const json* j = find(key)) {
      if (!j->is_number_integer()) fail(key, "expected an integer");
      v = j->get<int>();
    }
  }
  void field(const char* key, unsigned& v) {
    if (const json* j = find(key)) {
      if (!j->is_number_integer() || j->get<long long>() < 0) fail(key, "expected a non-negative integer");
      v = j->get<unsigned>();
    }
  }
  void field(const char* key, uint64_t& v) {
    if (const json* j = find(key)) {
      if (!j->is_number_unsigned() && !(j->is_number_integer() && j->get<long long>() >= 0))
        fail(key, "expected a non-negative integer");
      v = j->get<uint64_t>();
    }
  }
  void field(const char* key, bool& v) {
    if (const json* j = find(key)) {
      if (!j->is_boolean()) fail(key, "expected true or false");
      v = j->get<bool>();
    }
  }
  void field(const char* key, glm::vec3& v) {
    if (const json* j = find(key)) {
      if (!j->is_array() || j->size() != 3 || !(*j)[0].is_number() || !(*j)[1].is_number() ||
          !(*j)[2].is_number())
        fail(key, "expected an array of three numbers");
      v = {(*j)[0].get<float>(), (*j)[1].get<float>(), (*j)[2].get<float>()};
    }
  }
  template <class E>
  void choice(const char* key, E& v, const EnumNames<E>& names) {
    if (const json* j = find(key)) {
      std::string expected;
      for (const auto& [value, name] : names.names) {
        if (j->is_string() && j->get<std::string>() == name) {
          v = value;
          return;
        }
        expected += (expected.empty() ? "" : ", ") + std::string(name);
      }
      fail(key, "expected one of " + expected);
    }
  }
  void finish() { finish_frame(); }
  /// Accepts a key without reading it.
  void skip(const char* key) { frames_.back().known.insert(key); }

 private:
  struct Frame {
    const json* object;
    std::string path;
    std::set<std::string> known;
  };

  const json* find(const char* key) {
    Frame& frame = frames_.back();
    frame.known.insert(key);
    const auto it = frame.object->find(key);
    return it == frame.object->end() ? nullptr : &*it;
  }
  [[noreturn]] void fail(const std::string& key, const std::string& why) const {
    throw InputError(source_, frames_.back().path + key + ": " + why);
  }
  void finish_frame() {
    const Frame& frame = frames_.back();
    for (const auto& [key, value] : frame.object->items())
      if (!frame.known.count(key)) fail(key, "unknown parameter");
    frames_.pop_back();
  }

  std::string source_;
  std::vector<Frame> frames_;
};

template <class V>
void visit_strokes(V& v, StrokeParams& s) {
  v.field("r_min", s.sampler.r_min);
  v.field("r_max", s.sampler.r_max);
  v.field("k", s.sampler.k);
  v.field("background_radius", s.sampler.background_radius);
  v.field("fill_gaps", s.sampler.fill_gaps);
  v.choice("direction", s.shape.direction, kDirections);
  v.choice("color", s.shape.color, kColors);
  v.field("weight_epsilon", s.shape.weight_epsilon);
  v.field("size_min", s.shape.size_min);
  v.field("size_max", s.shape.size_max);
  v.field("length_max", s.shape.length_max);
  v.field("gradient_full", s.shape.gradient_full);
  v.field("direction_window", s.shape.direction_window);
  v.field("blur_radius", s.shape.blur_radius);
  v.field("window_length", s.merge.window_length);
  v.field("window_ratio", s.merge.ratio);
  v.field("angle_threshold", s.merge.angle_threshold);
  v.field("max_group_size", s.merge.max_group_size);
}

// The one list of parameters and their JSON names.
template <class V>
void visit(V& v, GenerateParams& p) {
  v.field("seed", p.seed);
  v.section("canvas", [&] {
    v.field("size", p.canvas.width);
    v.field("height", p.canvas.height);
    v.field("yaw", p.canvas.framing.yaw_degrees);
    v.field("pitch", p.canvas.framing.pitch_degrees);
    v.field("fov", p.canvas.framing.fov_y_degrees);
    v.field("margin", p.canvas.framing.margin);
    v.field("ambient", p.canvas.ambient);
    v.field("diffuse", p.canvas.diffuse);
    v.field("depth_discontinuity", p.canvas.depth_discontinuity);
    v.choice("albedo", p.canvas.albedo_source, kAlbedos);
    v.field("base_color", p.canvas.base_color);
  });
  v.section("strokes", [&] { visit_strokes(v, p.strokes); });
  v.section("relief", [&] {
    v.field("height_ratio", p.relief.inflate.height_ratio);
    v.field("profile_samples", p.relief.inflate.profile_samples);
    v.choice("profile", p.relief.inflate.profile, kProfiles);
    v.field("fix_jags", p.relief.inflate.fix_jags);
    v.choice("footprint", p.relief.outline.shape, kShapes);
    p.relief.inflate.shape = p.relief.outline.shape;
    v.field("min_width_px", p.relief.outline.min_width_px);
    v.field("closing_radius_px", p.relief.outline.closing_radius_px);
    v.field("simplify_px", p.relief.outline.simplify_px);
    v.field("edge_length_px", p.relief.outline.edge_length_px);
    v.field("min_area_px", p.relief.outline.min_area_px);
    v.field("max_polygon_points", p.relief.outline.max_polygon_points);
    v.field("prune", p.relief.spine.prune);
    v.field("edge_swaps", p.relief.spine.edge_swaps);
    v.field("smooth_iterations", p.relief.smooth.iterations);
    v.field("smooth_lambda", p.relief.smooth.lambda);
    v.field("threads", p.relief.threads);
  });
  v.section("compose", [&] {
    v.field("resolution", p.compose.resolution);
    v.field("pile", p.compose.pile);
    v.field("canvas_color", p.compose.canvas_color);
  });
  v.section("maps", [&] { v.field("resolution", p.bake.resolution); });
  v.section("material", [&] {
    v.field("ambient", p.material.shading.ambient);
    v.field("diffuse", p.material.shading.diffuse);
    v.field("specular", p.material.shading.specular);
    v.field("shininess", p.material.shading.shininess);
    v.field("metallic", p.material.shading.metallic);
    v.field("tint", p.material.tint);
    v.field("tint_amount", p.material.tint_amount);
    v.field("pbr_metallic", p.material.pbr_metallic);
    v.field("pbr_roughness", p.material.pbr_roughness);
  });
  v.section("preview", [&] {
    v.field("light", p.light_offset);
    v.field("self_shadowing", p.preview.self_shadowing);
    v.field("shadow_max", p.preview.shadow_max);
    v.field("turntable", p.turntable);
  });
  v.section("outline", [&] {
    v.field("t_min", p.outline.hull.t_min);
    v.field("t_max", p.outline.hull.t_max);
    v.field("constant_width", p.outline.hull.constant_width);
    v.field("silhouette_only", p.outline.silhouette_only);
    v.field("bands", p.outline.bands);
    v.field("ambient", p.outline.ambient);
    v.field("outline_color", p.outline.outline_color);
    v.field("base_color", p.outline.base_color);
    v.field("light_direction", p.outline.light_direction);
    v.field("background", p.outline.background);
  });
  v.section("planar", [&] {
    v.field("background", p.planar.background);
    v.field("opacity", p.planar.opacity);
    v.field("min_width_px", p.planar.min_width_px);
    v.field("jitter", p.planar.jitter);
  });
  v.section("form", [&] {
    v.choice("mode", p.form.mode, kFormModes);
    v.field("depth", p.form.depth);
    v.field("compression", p.form.compression);
    v.field("step_threshold", p.form.step_threshold);
    v.field("unsharp_amount", p.form.unsharp_amount);
    v.field("unsharp_radius", p.form.unsharp_radius);
    v.field("tolerance", p.form.tolerance);
    v.field("max_iterations", p.form.max_iterations);
  });
  v.section("export", [&] {
    v.field("split_groups", p.relief_glb.split_groups);
    v.field("maps", p.maps);
    v.field("canvas_depth", p.relief_glb.canvas_depth);
    v.field("solid", p.solid);
    v.field("width_mm", p.solid_params.width_mm);
    v.field("base_mm", p.solid_params.base_mm);
    v.field("relief_scale", p.solid_params.relief_scale);
    v.field("solid_cells", p.solid_params.max_cells);
  });
}

// The form's values within their ranges; the error names the field.
void check_form_params(const FormParams& form, const std::string& source) {
  const auto require = [&](bool ok, const char* key, const std::string& range) {
    if (!ok) throw InputError(source, std::string("form.") + key + ": expected a number in " + range);
  };
  const auto within = [](float v, const float(&range)[2]) { return v >= range[0] && v <= range[1]; };
  require(within(form.depth, kFormDepthRange), "depth", "[0, 0.5]");
  require(within(form.compression, kFormCompressionRange), "compression", "[0, 100]");
  require(form.step_threshold > 0.0f && std::isfinite(form.step_threshold), "step_threshold", "(0, inf)");
  require(form.unsharp_amount >= 0.0f && std::isfinite(form.unsharp_amount), "unsharp_amount", "[0, inf)");
  require(form.unsharp_radius > 0.0f && std::isfinite(form.unsharp_radius), "unsharp_radius", "(0, inf)");
  require(form.tolerance > 0.0f && std::isfinite(form.tolerance), "tolerance", "(0, inf)");
  require(form.max_iterations >= 1, "max_iterations", "[1, inf)");
}

}  // namespace

GenerateParams style_preset(Style style) {
  GenerateParams p;
  p.style = style;
  p.relief.style = style;
  p.material = material_preset(style);
  p.form = form_defaults(style_name(style));
  p.relief_glb.canvas_color = p.compose.canvas_color;
  // Reliefs stand ~50× higher than impasto: a higher light keeps their shadows from swallowing the relief.
  if (is_relief(style)) p.light_offset = {-0.8f, 0.6f, 1.2f};
  return p;
}

json params_to_json(const GenerateParams& params) {
  GenerateParams copy = params;
  Writer writer;
  writer.result["style"] = std::string(style_name(params.style));
  visit(writer, copy);
  return writer.result;
}

void apply_params_json(const json& config, const std::string& source, GenerateParams* params) {
  Reader reader(config, source);
  Style style;
  config_style(config, source, &style);  // validates the name; the caller picked the preset from it
  reader.skip("style");
  visit(reader, *params);
  reader.finish();
  check_form_params(params->form, source);
}

bool config_style(const json& config, const std::string& source, Style* style) {
  if (!config.is_object() || !config.contains("style")) return false;
  const json& name = config["style"];
  if (!name.is_string()) throw InputError(source, "style: expected a string");
  try {
    *style = parse_style(name.get<std::string>());
  } catch (const UsageError& e) {
    throw InputError(source, std::string("style: ") + e.what());
  }
  return true;
}

json builtin_presets() {
  json presets = json::object();
  for (Style s : kAllStyles) presets[std::string(style_name(s))] = params_to_json(style_preset(s));
  return presets;
}

}  // namespace relievo
