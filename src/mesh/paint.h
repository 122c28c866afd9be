// Vertex painting by rules: what an artist would block in with a broad brush (regions, gradients,
// ridges), then soften. Writes the red channel (detail / outline weight) unless a rule says otherwise.
//
// A rules file (JSON):
// {
//   "albedo": [0.9, 0.85, 0.8],   optional: every vertex's RGB is set to this first
//   "base": 0.2,                  optional: red starts here (else the model's red; 0.5 without colours)
//   "smooth": 2,                  optional: umbrella smoothing passes after the rules (default 0)
//   "rules": [                    applied in order
//     {"type": "sphere", "center": [x, y, z], "radius": r, "falloff": w, "value": v},
//     {"type": "gradient", "axis": "y" | "-x" | [x, y, z], "from": a, "to": b, "values": [va, vb]},
//     {"type": "curvature", "convex": "high" | "low", "measure": "convex" | "concave" | "absolute",
//      "range": [lo, hi], "percentile": 95}
//   ]
// }
// Every rule also takes "units": "model" (default: model-space coordinates) or "box" (sphere centre in
// [0, 1]³ of the bounding box, radius and falloff as fractions of its diagonal; gradient positions as
// fractions of the model's extent along the axis), "blend": "mix" (default) | "max" | "min" | "add" |
// "multiply" | "subtract", "opacity" in [0, 1] (default 1), "channels": ["red"] (any of "red", "green",
// "blue") and an ignored "comment". Unknown fields are errors (they are usually typos).
#pragma once

#include <filesystem>
#include <glm/glm.hpp>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "mesh/mesh.h"

namespace relievo {

/// value inside `radius` of `center`, fading to nothing (smoothstep) over `falloff` beyond it.
struct SphereRule {
  glm::vec3 center{0.0f};
  float radius = 1.0f;   ///< > 0
  float falloff = 0.0f;  ///< >= 0, width of the soft edge
  float value = 1.0f;    ///< [0, 1]
};

/// Linear ramp along an axis: from_value at position `from`, to_value at `to`, constant beyond.
struct GradientRule {
  glm::vec3 axis{0.0f, 1.0f, 0.0f};  ///< unit
  float from = 0.0f, to = 1.0f;      ///< positions along the axis (from != to)
  float from_value = 0.0f, to_value = 1.0f;
};

/// Ridges from mean curvature H (positive convex), normalised robustly: k = clamp(m / s, 0, 1) where m is
/// max(H, 0), max(-H, 0) or |H| (measure) and s the `percentile`-th percentile of |H| over the vertices
/// whose |H| is not negligible. Value: lerp(range[0], range[1], k), or reversed when ridges are low.
struct CurvatureRule {
  enum class Measure { convex, concave, absolute };
  bool ridges_high = true;
  Measure measure = Measure::convex;
  float low = 0.0f, high = 1.0f;  ///< range
  float percentile = 95.0f;       ///< (0, 100]
};

struct PaintRule {
  enum class Blend { mix, max, min, add, multiply, subtract };
  std::variant<SphereRule, GradientRule, CurvatureRule> shape;
  bool box_units = false;                   ///< positions in bounding-box units (see the file format above)
  Blend blend = Blend::mix;                 ///< new = lerp(old, blend(old, value), weight × opacity)
  float opacity = 1.0f;                     ///< [0, 1]
  glm::bvec3 channels{true, false, false};  ///< which of R, G, B the rule writes
};

struct PaintRules {
  std::optional<glm::vec3> albedo;  ///< RGB in [0, 1] set on every vertex before the rules
  std::optional<float> base;        ///< red before the rules, [0, 1]
  int smooth = 0;                   ///< umbrella smoothing passes after the rules (>= 0)
  float smooth_lambda = 0.5f;       ///< smoothing step, (0, 1]
  std::vector<PaintRule> rules;
};

/// Parses rules (the format above). @p source_name names the file in messages.
/// @throws InputError "<source_name>: rules[2].radius: must be a positive number" and the like.
PaintRules paint_rules_from_json(const nlohmann::json& json, const std::string& source_name);

/// Reads and parses a rules file. @throws InputError (missing file, bad JSON, bad rules).
PaintRules read_paint_rules(const std::filesystem::path& path);

struct PaintReport {
  size_t rules_applied = 0;
  std::vector<size_t> vertices_affected;  ///< per rule: vertices with a non-zero weight
  int smoothing_passes = 0;
  float red_min = 0.0f, red_max = 0.0f, red_mean = 0.0f;  ///< of the result
  double milliseconds = 0.0;
};

struct PaintResult {
  Mesh mesh;  ///< the input with new colours
  PaintReport report;
};

/// Applies the rules in order, then `rules.smooth` smoothing passes over the channels any rule (or base)
/// wrote. Channels no rule names keep the model's albedo (or `albedo`). Results are clamped to [0, 1].
/// Deterministic. Missing colours start as grey 0.5.
PaintResult paint_mesh(const Mesh& mesh, const PaintRules& rules);

}  // namespace relievo
