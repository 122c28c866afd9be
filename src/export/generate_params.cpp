#include "export/generate_params.h"

#include <cstdio>
#include <cmath>
#include <algorithm>
#include <cstdlib>
#include <set>
#include <string_view>
#include <type_traits>
#include <vector>

#include "core/error.h"
#include "pipeline/style_family.h"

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

// The documented range of a numeric parameter; `checked` false = any value of its type.
struct Range {
  double lo = 0.0, hi = 0.0;
  bool checked = false;
};
constexpr Range in(double lo, double hi) {
  return {lo, hi, true};
}
constexpr Range kAny{};

std::string number_text(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", v);
  return text;
}

std::string range_text(Range r) {
  std::string text = "[";
  text += number_text(r.lo);
  text += ", ";
  text += number_text(r.hi);
  text += "]";
  return text;
}

bool inside(double v, Range r) {
  return !r.checked || (v >= r.lo && v <= r.hi);  // false for NaN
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
const EnumNames<AlbedoSource> kAlbedos{{{AlbedoSource::automatic, "auto"},
                                        {AlbedoSource::texture, "texture"},
                                        {AlbedoSource::vertex, "vertex"},
                                        {AlbedoSource::base, "base"}}};
const EnumNames<FormMode> kFormModes{{{FormMode::none, "none"}, {FormMode::depth, "depth"}}};
const EnumNames<ColorSource> kColors{{{ColorSource::target, "target"}, {ColorSource::albedo, "albedo"}}};

// The object tree both writers fill: section() nests the fields its body writes under `key`.
class TreeWriter {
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

 protected:
  json* current_ = &result;
};

// Writes every visited field into a JSON object tree.
class Writer : public TreeWriter {
 public:
  void field(const char* key, float& v, Range = kAny) { (*current_)[key] = tidy(v); }
  void field(const char* key, int& v, Range = kAny) { (*current_)[key] = v; }
  void field(const char* key, unsigned& v, Range = kAny) { (*current_)[key] = v; }
  void field(const char* key, uint64_t& v, Range = kAny) { (*current_)[key] = v; }
  void field(const char* key, bool& v) { (*current_)[key] = v; }
  void field(const char* key, std::string& v) { (*current_)[key] = v; }

  void field(const char* key, glm::vec3& v, Range = kAny) {
    (*current_)[key] = {tidy(v.x), tidy(v.y), tidy(v.z)};
  }
  void field(const char* key, CanvasLength& v, Range = kAny) {
    if (!v.pixels) {
      (*current_)[key] = tidy(v.value);
      return;
    }
    char text[40];
    std::snprintf(text, sizeof text, "%.7gpx", double(v.value));
    (*current_)[key] = std::string(text);
  }
  template <class E>
  void choice(const char* key, E& v, const EnumNames<E>& names) {
    for (const auto& [value, name] : names.names)
      if (value == v) (*current_)[key] = std::string(name);
  }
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
  void field(const char* key, float& v, Range range = kAny) {
    if (const json* j = find(key)) {
      if (!j->is_number()) fail(key, "expected a number");
      check(key, j->get<double>(), range);
      v = j->get<float>();
    }
  }
  void field(const char* key, int& v, Range range = kAny) {
    if (const json* j = find(key)) {
      if (!j->is_number_integer()) fail(key, "expected an integer");
      check(key, j->get<double>(), range);
      v = j->get<int>();
    }
  }
  void field(const char* key, unsigned& v, Range range = kAny) {
    if (const json* j = find(key)) {
      if (!j->is_number_integer() || j->get<long long>() < 0) fail(key, "expected a non-negative integer");
      check(key, j->get<double>(), range);
      v = j->get<unsigned>();
    }
  }
  void field(const char* key, uint64_t& v, Range range = kAny) {
    if (const json* j = find(key)) {
      if (!j->is_number_unsigned() && !(j->is_number_integer() && j->get<long long>() >= 0))
        fail(key, "expected a non-negative integer");
      check(key, j->get<double>(), range);
      v = j->get<uint64_t>();
    }
  }
  void field(const char* key, bool& v) {
    if (const json* j = find(key)) {
      if (!j->is_boolean()) fail(key, "expected true or false");
      v = j->get<bool>();
    }
  }
  void field(const char* key, std::string& v) {
    if (const json* j = find(key)) {
      if (!j->is_string()) fail(key, "expected a string");
      v = j->get<std::string>();
    }
  }
  void field(const char* key, glm::vec3& v, Range range = kAny) {
    if (const json* j = find(key)) {
      if (!j->is_array() || j->size() != 3 || !(*j)[0].is_number() || !(*j)[1].is_number() ||
          !(*j)[2].is_number())
        fail(key, "expected an array of three numbers");
      for (size_t i = 0; i < 3; ++i) check(key, (*j)[i].get<double>(), range);
      v = {(*j)[0].get<float>(), (*j)[1].get<float>(), (*j)[2].get<float>()};
    }
  }
  void field(const char* key, CanvasLength& v, Range = kAny) {
    const json* j = find(key);
    if (!j) return;
    const char* expected = "expected a fraction of the canvas width (a number >= 0) or pixels (\"12px\")";
    if (j->is_number()) {
      const float value = j->get<float>();
      if (!(value >= 0.0f) || !std::isfinite(value)) fail(key, expected);
      v = {value, false};
      return;
    }
    if (!j->is_string()) fail(key, expected);
    const std::string text = j->get<std::string>();
    char* end = nullptr;
    const float value = std::strtof(text.c_str(), &end);
    if (end == text.c_str() || std::string(end) != "px" || !(value >= 0.0f) || !std::isfinite(value))
      fail(key, expected);
    v = {value, true};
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
  void check(const std::string& key, double value, Range range) const {
    if (!inside(value, range)) fail(key, number_text(value) + " is outside " + range_text(range));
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

// Checks every visited value against its range.
class Checker {
 public:
  explicit Checker(std::string source) : source_(std::move(source)) {}

  template <class Body>
  void section(const char* key, Body&& body) {
    const std::string parent = path_;
    path_ += std::string(key) + ".";
    body();
    path_ = parent;
  }
  template <class T>
  void field(const char* key, T& v, Range range = kAny) {
    if (!inside(double(v), range))
      throw InputError(source_,
                       path_ + key + ": " + number_text(double(v)) + " is outside " + range_text(range));
  }
  void field(const char* key, glm::vec3& v, Range range = kAny) {
    for (int i = 0; i < 3; ++i) field(key, v[i], range);
  }
  // A length's range is in canvas widths; pixel lengths are checked once resolved (check_rules).
  void field(const char* key, CanvasLength& v, Range range = kAny) {
    if (!v.pixels) field(key, v.value, range);
  }
  void field(const char*, bool&) {}
  void field(const char*, std::string&) {}
  template <class E>
  void choice(const char*, E&, const EnumNames<E>&) {}

 private:
  std::string source_;
  std::string path_;
};

// Writes the range of every ranged field as [lo, hi].
class RangeWriter : public TreeWriter {
 public:
  template <class T>
  void field(const char* key, T&, Range range = kAny) {
    if (range.checked) (*current_)[key] = {range.lo, range.hi};
  }
  void field(const char*, bool&) {}
  void field(const char*, std::string&) {}
  template <class E>
  void choice(const char*, E&, const EnumNames<E>&) {}
};

template <class V>
void visit_strokes(V& v, StrokeParams& s, CanvasLengths& lengths) {
  v.field("r_min", lengths.r_min, in(0.0001, 0.5));
  v.field("r_max", lengths.r_max, in(0.0001, 0.5));
  v.field("k", s.sampler.k, in(1, 1000));
  v.field("background_radius", s.sampler.background_radius, in(0, 512));
  v.field("fill_gaps", s.sampler.fill_gaps);
  v.choice("direction", s.shape.direction, kDirections);
  v.choice("color", s.shape.color, kColors);
  v.field("weight_epsilon", s.shape.weight_epsilon, in(0.001, 1000));
  v.field("size_min", lengths.size_min, in(0.0001, 1));
  v.field("size_max", lengths.size_max, in(0.0001, 1));
  v.field("length_max", s.shape.length_max, in(0.5, 1));
  v.field("gradient_full", lengths.gradient_full, in(0.001, 10000));
  v.field("direction_window", s.shape.direction_window, in(0, 64));
  v.field("blur_radius", s.shape.blur_radius, in(0, 64));
  v.field("window_length", lengths.window_length, in(0.0001, 4));
  v.field("window_ratio", s.merge.ratio, in(1, 100));
  v.field("angle_threshold", s.merge.angle_threshold, in(0, 90));
  v.field("max_group_size", s.merge.max_group_size, in(0, 100000));
  v.field("across_weight", s.merge.across_weight, in(1, 100));
  v.field("curved", s.shape.curved);
  v.field("path_steps", s.shape.streamline.steps, in(2, kStrokePathPoints - 1));
  v.field("max_turn", s.shape.streamline.max_turn_degrees, in(1, 180));
  v.field("max_bend", s.shape.streamline.max_bend_degrees, in(1, 180));
  v.field("depth_layers", s.depth_layers, in(1, 64));
  v.field("lightness_jitter", s.colors.lightness_jitter, in(0, 1));
  v.field("chroma_jitter", s.colors.chroma_jitter, in(0, 1));
  v.field("hue_jitter", s.colors.hue_jitter, in(0, 180));
  v.field("group_drift", s.colors.group_drift, in(0, 1));
}

template <class V>
void visit_marks(V& v, BrushMarks& m) {
  v.field("enabled", m.enabled);
  v.field("bristle_spacing", m.bristle_spacing, in(0.0001, 0.1));
  v.field("spacing_jitter", m.spacing_jitter, in(0, 1));
  v.field("ridge_depth", m.ridge_depth, in(0, 1));
  v.field("load_jitter", m.load_jitter, in(0, 1));
  v.field("start_load", m.start_load, in(0, 4));
  v.field("tail", m.tail, in(0, 1));
  v.field("streaks", m.streaks, in(0, 1));
  v.field("plateau", m.plateau, in(0, 1));
  v.field("edge_ridge", m.edge_ridge, in(0, 4));
}

template <class V>
void visit_canvas(V& v, CanvasParams& c) {
  v.field("size", c.width, in(16, 8192));
  v.field("height", c.height, in(0, 8192));
  v.field("yaw", c.framing.yaw_degrees, in(-3600, 3600));
  v.field("pitch", c.framing.pitch_degrees, in(-89, 89));
  v.field("fov", c.framing.fov_y_degrees, in(1, 170));
  v.field("margin", c.framing.margin, in(0, 0.95));
  v.field("ambient", c.ambient, in(0, 1));
  v.field("diffuse", c.diffuse, in(0, 1));
  v.field("depth_discontinuity", c.depth_discontinuity, in(1e-4, 10));
  v.choice("albedo", c.albedo_source, kAlbedos);
  v.field("base_color", c.base_color, in(0, 1));
}

template <class V>
void visit_relief(V& v, ReliefParams& r, CanvasLengths& lengths) {
  v.field("height_ratio", r.inflate.height_ratio, in(0, 1000));
  v.field("profile_samples", r.inflate.profile_samples, in(0, 32));
  v.choice("profile", r.inflate.profile, kProfiles);
  v.field("fix_jags", r.inflate.fix_jags);
  v.choice("footprint", r.outline.shape, kShapes);  // the inflation's shape follows it (pipeline_params.h)
  v.field("min_width_px", r.outline.min_width_px, in(0, 64));
  v.field("closing_radius", lengths.closing_radius, in(0, 0.1));
  v.field("simplify_px", r.outline.simplify_px, in(0, 16));
  v.field("edge_length_px", r.outline.edge_length_px, in(0, 256));
  v.field("min_area_px", r.outline.min_area_px, in(0, 1e6));
  v.field("max_polygon_points", r.outline.max_polygon_points, in(16, 100000));
  v.field("prune", r.spine.prune);
  v.field("edge_swaps", r.spine.edge_swaps);
  v.field("smooth_iterations", r.smooth.iterations, in(0, 1000));
  v.field("smooth_lambda", r.smooth.lambda, in(0, 2));
  v.field("threads", r.threads, in(0, 256));
  v.section("marks", [&] { visit_marks(v, r.marks); });
}

template <class V>
void visit_looks(V& v, GenerateParams& p) {
  v.section("material", [&] {
    v.field("ambient", p.material.shading.ambient, in(0, 1));
    v.field("diffuse", p.material.shading.diffuse, in(0, 2));
    v.field("specular", p.material.shading.specular, in(0, 4));
    v.field("shininess", p.material.shading.shininess, in(0.01, 4096));
    v.field("metallic", p.material.shading.metallic, in(0, 1));
    v.field("tint", p.material.tint, in(0, 1));
    v.field("tint_amount", p.material.tint_amount, in(0, 1));
    v.field("pbr_metallic", p.material.pbr_metallic, in(0, 1));
    v.field("pbr_roughness", p.material.pbr_roughness, in(0, 1));
  });
  v.section("preview", [&] {
    v.field("light", p.light_offset, in(-100, 100));
    v.field("self_shadowing", p.preview.self_shadowing);
    v.field("shadow_max", p.preview.shadow_max, in(1, 4096));
    v.field("light_size", p.preview.light_size, in(0, 10));
    v.field("turntable", p.turntable, in(0, 3600));
  });
  v.section("outline", [&] {
    v.field("t_min", p.outline.hull.t_min, in(0, 1));
    v.field("t_max", p.outline.hull.t_max, in(0, 1));
    v.field("constant_width", p.outline.hull.constant_width);
    v.field("silhouette_only", p.outline.silhouette_only);
    v.field("bands", p.outline.bands, in(2, 64));
    v.field("ambient", p.outline.ambient, in(0, 1));
    v.field("outline_color", p.outline.outline_color, in(0, 1));
    v.field("base_color", p.outline.base_color, in(0, 1));
    v.field("light_direction", p.outline.light_direction, in(-1, 1));
    v.field("background", p.outline.background, in(0, 1));
  });
  v.section("planar", [&] {
    v.field("background", p.planar.background, in(0, 1));
    v.field("opacity", p.planar.opacity, in(0.001, 1));
    v.field("min_width_px", p.planar.min_width_px, in(0, 64));
    v.field("jitter", p.planar.jitter, in(0, 1));
  });
}

// The one list of parameters, their JSON names and their documented ranges.
template <class V>
void visit(V& v, GenerateParams& p) {
  v.field("seed", p.seed);
  v.section("canvas", [&] { visit_canvas(v, p.canvas); });
  v.section("strokes", [&] { visit_strokes(v, p.strokes, p.lengths); });
  v.section("relief", [&] { visit_relief(v, p.relief, p.lengths); });
  v.section("form", [&] {
    v.choice("mode", p.form.mode, kFormModes);
    v.field("depth", p.form.depth, in(kFormDepthRange[0], kFormDepthRange[1]));
    v.field("compression", p.form.compression, in(kFormCompressionRange[0], kFormCompressionRange[1]));
    v.field("step_threshold", p.form.step_threshold, in(1e-4, 10));
    v.field("unsharp_amount", p.form.unsharp_amount, in(0, 100));
    v.field("unsharp_radius", p.form.unsharp_radius, in(1e-4, 0.5));
    v.field("tolerance", p.form.tolerance, in(1e-8, 1));
    v.field("max_iterations", p.form.max_iterations, in(1, 10000));
    v.field("max_solve_width", p.form.max_solve_width, in(16, 8192));
    v.field("balance", p.form.balance, in(0, 1));
    v.field("balance_radius", p.form.balance_radius, in(1e-3, 0.5));
  });
  v.section("palette", [&] {
    v.field("chart", p.palette.chart);
    v.field("blend", p.palette.blend, in(kPaletteBlendRange[0], kPaletteBlendRange[1]));
    v.section("mood", [&] {
      v.field("energetic", p.palette.mood.energetic, in(-1, 1));
      v.field("warm", p.palette.mood.warm, in(-1, 1));
      v.field("soft", p.palette.mood.soft, in(-1, 1));
    });
  });
  v.section("compose", [&] {
    v.field("resolution", p.compose.resolution, in(0, 8192));
    v.field("pile", p.compose.pile);
    v.field("pile_share", p.compose.pile_share, in(0, 1));
    v.field("lift_radius", p.compose.lift_radius, in(0, 0.05));
    v.field("canvas_color", p.compose.canvas_color, in(0, 1));
  });
  v.section("maps", [&] { v.field("resolution", p.bake.resolution, in(0, 8192)); });
  visit_looks(v, p);
  v.section("export", [&] {
    v.field("split_groups", p.relief_glb.split_groups);
    v.field("maps", p.maps);
    v.field("canvas_depth", p.relief_glb.canvas_depth, in(0, 1));
    v.field("solid", p.solid);
    v.field("width_mm", p.solid_params.width_mm, in(1, 10000));
    v.field("base_mm", p.solid_params.base_mm, in(0.1, 1000));
    v.field("relief_scale", p.solid_params.relief_scale, in(0.01, 1000));
    v.field("solid_cells", p.solid_params.max_cells, in(1, 4096));
  });
}

// The rules between parameters that ranges alone cannot say.
void check_rules(const GenerateParams& p, const std::string& source) {
  const auto fail = [&](const std::string& why) { throw InputError(source, why); };
  const SamplerParams& s = p.strokes.sampler;
  if (s.r_max < s.r_min) fail("strokes.r_max must be at least strokes.r_min");
  if (s.r_max > 64.0f * s.r_min) fail("strokes.r_max must be at most 64 times strokes.r_min");
  if (p.strokes.shape.size_max < p.strokes.shape.size_min)
    fail("strokes.size_max must be at least strokes.size_min");
  if (p.outline.light_direction == glm::vec3(0.0f)) fail("outline.light_direction must not be zero");
}

template <class E>
std::vector<std::pair<std::string, E>> choices(const EnumNames<E>& names) {
  std::vector<std::pair<std::string, E>> list;
  for (const auto& [value, name] : names.names) list.emplace_back(std::string(name), value);
  return list;
}

}  // namespace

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
  const std::string chart = params->palette.chart;
  visit(reader, *params);
  if (params->palette.chart != chart) params->palette.colors = {};  // a new chart is read when it is used
  reader.finish();
  check_rules(*params, source);
}

void check_params(const GenerateParams& params, const std::string& source) {
  GenerateParams copy = params;
  Checker checker(source);
  visit(checker, copy);
  resolve_lengths(&copy);
  check_rules(copy, source);
}

json parameter_ranges() {
  GenerateParams any;
  RangeWriter writer;
  visit(writer, any);
  return writer.result;
}

std::vector<std::pair<std::string, DirectionSource>> direction_choices() {
  return choices(kDirections);
}

std::vector<std::pair<std::string, Profile>> profile_choices() {
  return choices(kProfiles);
}

std::vector<std::pair<std::string, AlbedoSource>> albedo_choices() {
  return choices(kAlbedos);
}

std::vector<std::pair<std::string, FormMode>> form_mode_choices() {
  return choices(kFormModes);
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

}  // namespace relievo
