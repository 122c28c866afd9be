// Parsing and checking paint rules files (the format is documented in paint.h).
#include <cmath>
#include <initializer_list>

#include "core/error.h"
#include "core/report.h"
#include "mesh/paint.h"

namespace relievo {

namespace {

using nlohmann::json;

class RulesParser {
 public:
  explicit RulesParser(const std::string& source) : source_(source) {}

  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw InputError(source_, where + ": " + what);
  }

  void only_keys(const json& object, const std::string& where,
                 std::initializer_list<const char*> allowed) const {
    for (const auto& item : object.items()) {
      bool known = false;
      for (const char* key : allowed) known = known || item.key() == key;
      if (!known) fail(where, "unknown field '" + item.key() + "'");
    }
  }

  float number(const json& object, const std::string& where, const char* key, std::optional<float> fallback,
               float lo, float hi, bool lo_exclusive = false) const {
    const std::string field = where.empty() ? std::string(key) : where + "." + key;
    if (!object.contains(key)) {
      if (!fallback) fail(field, "missing");
      return *fallback;
    }
    const json& value = object[key];
    if (!value.is_number() || !std::isfinite(value.get<double>())) fail(field, "must be a number");
    const float x = value.get<float>();
    if (x < lo || x > hi || (lo_exclusive && x == lo)) {
      std::string range(lo_exclusive ? "(" : "[");
      range.append(trim(lo)).append(", ").append(trim(hi)).append("]");
      fail(field, "must be in " + range + ", not " + value.dump());
    }
    return x;
  }

  glm::vec3 vector3(const json& value, const std::string& field) const {
    if (!value.is_array() || value.size() != 3) fail(field, "must be an array of three numbers");
    glm::vec3 v;
    for (int k = 0; k < 3; ++k) {
      if (!value[size_t(k)].is_number() || !std::isfinite(value[size_t(k)].get<double>()))
        fail(field, "must be an array of three numbers");
      v[k] = value[size_t(k)].get<float>();
    }
    return v;
  }

  std::string word(const json& object, const std::string& where, const char* key, const std::string& fallback,
                   std::initializer_list<const char*> choices) const {
    if (!object.contains(key)) return fallback;
    const json& value = object[key];
    std::string list;
    for (const char* choice : choices) {
      if (value.is_string() && value.get<std::string>() == choice) return choice;
      list += std::string(list.empty() ? "" : ", ") + "\"" + choice + "\"";
    }
    fail(where + "." + key, "must be one of " + list);
  }

  PaintRule rule(const json& object, const std::string& where) const {
    if (!object.is_object()) fail(where, "must be an object");
    if (!object.contains("type")) fail(where, "missing \"type\" (\"sphere\", \"gradient\" or \"curvature\")");
    const std::string type = word(object, where, "type", "", {"sphere", "gradient", "curvature"});
    PaintRule rule;
    rule.box_units = word(object, where, "units", "model", {"model", "box"}) == "box";
    const std::string blend =
        word(object, where, "blend", "mix", {"mix", "max", "min", "add", "multiply", "subtract"});
    rule.blend = blend == "mix"        ? PaintRule::Blend::mix
                 : blend == "max"      ? PaintRule::Blend::max
                 : blend == "min"      ? PaintRule::Blend::min
                 : blend == "add"      ? PaintRule::Blend::add
                 : blend == "multiply" ? PaintRule::Blend::multiply
                                       : PaintRule::Blend::subtract;
    rule.opacity = number(object, where, "opacity", 1.0f, 0.0f, 1.0f);
    if (object.contains("channels")) rule.channels = channels(object["channels"], where + ".channels");
    if (object.contains("comment") && !object["comment"].is_string())
      fail(where + ".comment", "must be a string");
    if (type == "sphere")
      rule.shape = sphere_rule(object, where);
    else if (type == "gradient")
      rule.shape = gradient_rule(object, where);
    else
      rule.shape = curvature_rule(object, where);
    return rule;
  }

 private:
  SphereRule sphere_rule(const json& object, const std::string& where) const {
    only_keys(
        object, where,
        {"type", "units", "blend", "opacity", "channels", "comment", "center", "radius", "falloff", "value"});
    SphereRule sphere;
    if (!object.contains("center")) fail(where + ".center", "missing");
    sphere.center = vector3(object["center"], where + ".center");
    sphere.radius = number(object, where, "radius", std::nullopt, 0.0f, 1e30f, true);
    sphere.falloff = number(object, where, "falloff", 0.0f, 0.0f, 1e30f);
    sphere.value = number(object, where, "value", std::nullopt, 0.0f, 1.0f);
    return sphere;
  }

  GradientRule gradient_rule(const json& object, const std::string& where) const {
    only_keys(object, where,
              {"type", "units", "blend", "opacity", "channels", "comment", "axis", "from", "to", "values"});
    GradientRule gradient;
    gradient.axis = axis(object, where);
    gradient.from = number(object, where, "from", std::nullopt, -1e30f, 1e30f);
    gradient.to = number(object, where, "to", std::nullopt, -1e30f, 1e30f);
    if (gradient.from == gradient.to) fail(where, "\"from\" and \"to\" must differ");
    const glm::vec2 values = pair(object, where, "values", std::nullopt);
    gradient.from_value = values.x;
    gradient.to_value = values.y;
    return gradient;
  }

  CurvatureRule curvature_rule(const json& object, const std::string& where) const {
    only_keys(object, where,
              {"type", "units", "blend", "opacity", "channels", "comment", "convex", "measure", "range",
               "percentile"});
    CurvatureRule curvature;
    curvature.ridges_high = word(object, where, "convex", "high", {"high", "low"}) == "high";
    const std::string measure = word(object, where, "measure", "convex", {"convex", "concave", "absolute"});
    curvature.measure = measure == "convex"    ? CurvatureRule::Measure::convex
                        : measure == "concave" ? CurvatureRule::Measure::concave
                                               : CurvatureRule::Measure::absolute;
    const glm::vec2 range = pair(object, where, "range", glm::vec2(0.0f, 1.0f));
    curvature.low = range.x;
    curvature.high = range.y;
    curvature.percentile = number(object, where, "percentile", 95.0f, 0.0f, 100.0f, true);
    return curvature;
  }
  static std::string trim(float x) {
    std::string s = std::to_string(x);
    while (s.size() > 1 && s.back() == '0') s.pop_back();
    if (!s.empty() && s.back() == '.') s.pop_back();
    return std::abs(x) >= 1e29f ? (x < 0 ? "-inf" : "inf") : s;
  }

  glm::bvec3 channels(const json& value, const std::string& field) const {
    if (!value.is_array() || value.empty())
      fail(field, "must be a non-empty array of \"red\", \"green\", \"blue\"");
    glm::bvec3 mask(false);
    for (const json& name : value) {
      const std::string s = name.is_string() ? name.get<std::string>() : "";
      if (s == "red")
        mask.x = true;
      else if (s == "green")
        mask.y = true;
      else if (s == "blue")
        mask.z = true;
      else
        fail(field, "must list only \"red\", \"green\" and \"blue\", not " + name.dump());
    }
    return mask;
  }

  glm::vec3 axis(const json& object, const std::string& where) const {
    if (!object.contains("axis")) fail(where + ".axis", "missing");
    const json& value = object["axis"];
    if (value.is_string()) {
      const std::string s = value.get<std::string>();
      const float sign = !s.empty() && s[0] == '-' ? -1.0f : 1.0f;
      const std::string name = sign < 0.0f ? s.substr(1) : (!s.empty() && s[0] == '+' ? s.substr(1) : s);
      if (name == "x") return {sign, 0.0f, 0.0f};
      if (name == "y") return {0.0f, sign, 0.0f};
      if (name == "z") return {0.0f, 0.0f, sign};
      fail(where + ".axis",
           "must be \"x\", \"y\", \"z\" (optionally with - in front) or an array of three numbers");
    }
    const glm::vec3 v = vector3(value, where + ".axis");
    if (!(glm::length(v) > 0.0f)) fail(where + ".axis", "must not be the zero vector");
    return glm::normalize(v);
  }

  glm::vec2 pair(const json& object, const std::string& where, const char* key,
                 std::optional<glm::vec2> fallback) const {
    const std::string field = where + "." + key;
    if (!object.contains(key)) {
      if (!fallback) fail(field, "missing");
      return *fallback;
    }
    const json& value = object[key];
    if (!value.is_array() || value.size() != 2) fail(field, "must be an array of two numbers in [0, 1]");
    glm::vec2 v;
    for (int k = 0; k < 2; ++k) {
      const json& x = value[size_t(k)];
      if (!x.is_number() || !(x.get<double>() >= 0.0 && x.get<double>() <= 1.0))
        fail(field, "must be an array of two numbers in [0, 1]");
      v[k] = x.get<float>();
    }
    return v;
  }

  const std::string& source_;
};

}  // namespace

PaintRules paint_rules_from_json(const json& document, const std::string& source_name) {
  const RulesParser parser(source_name);
  if (!document.is_object()) parser.fail("rules file", "must be a JSON object with a \"rules\" array");
  parser.only_keys(document, "rules file", {"albedo", "base", "smooth", "smooth_lambda", "rules", "comment"});
  PaintRules rules;
  if (document.contains("albedo")) {
    const glm::vec3 albedo = parser.vector3(document["albedo"], "albedo");
    if (glm::any(glm::lessThan(albedo, glm::vec3(0.0f))) ||
        glm::any(glm::greaterThan(albedo, glm::vec3(1.0f))))
      parser.fail("albedo", "components must be in [0, 1]");
    rules.albedo = albedo;
  }
  if (document.contains("base")) rules.base = parser.number(document, "", "base", std::nullopt, 0.0f, 1.0f);
  if (document.contains("smooth")) {
    const json& smooth = document["smooth"];
    if (!smooth.is_number_integer() || smooth.get<long long>() < 0 || smooth.get<long long>() > 10000)
      parser.fail("smooth", "must be a whole number of passes in [0, 10000]");
    rules.smooth = int(smooth.get<long long>());
  }
  rules.smooth_lambda = parser.number(document, "", "smooth_lambda", 0.5f, 0.0f, 1.0f, true);
  if (!document.contains("rules") || !document["rules"].is_array())
    parser.fail("rules", "missing, or not an array");
  const json& list = document["rules"];
  for (size_t i = 0; i < list.size(); ++i)
    rules.rules.push_back(parser.rule(list[i], "rules[" + std::to_string(i) + "]"));
  return rules;
}

PaintRules read_paint_rules(const std::filesystem::path& path) {
  return paint_rules_from_json(read_json(path), path.string());
}

}  // namespace relievo
