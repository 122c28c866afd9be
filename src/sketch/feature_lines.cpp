#include "sketch/feature_lines.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/gtc/constants.hpp>

#include "core/blur.h"
#include "core/error.h"
#include "core/parallel.h"

namespace relievo {

namespace {

constexpr std::array<glm::ivec2, 8> kSteps = {glm::ivec2{1, 0}, {1, -1}, {0, -1}, {-1, -1},
                                              {-1, 0},          {-1, 1}, {0, 1},  {1, 1}};

// The four normal orientations tried: 0°, 45°, 90°, 135° (x right, y down), as pixel steps.
constexpr std::array<glm::ivec2, 4> kNormals = {glm::ivec2{1, 0}, {1, 1}, {0, 1}, {-1, 1}};

void check(const Image<float>& luminance, const FeatureLineParams& p) {
  if (luminance.empty()) throw InputError("feature lines of an empty image");
  const auto in = [](float v, float lo, float hi) { return v >= lo && v <= hi; };
  if (!in(p.separation, 1.0f, 32.0f)) throw InputError("feature-line separation is outside [1, 32] px");
  if (!in(p.sigma, 0.3f, 16.0f)) throw InputError("feature-line sigma is outside [0.3, 16] px");
  if (!in(p.threshold, 0.0f, 1.0f)) throw InputError("feature-line threshold is outside [0, 1]");
  if (!in(p.tolerance, 0.0f, 1.0f)) throw InputError("feature-line tolerance is outside [0, 1]");
}

// One pixel's best responses over the four normal orientations.
struct Response {
  float edge = 0.0f, line = 0.0f;
  uint8_t edge_direction = 0, line_direction = 0, line_kind = 0;
  uint8_t edge_normal = 0, line_normal = 0;  // index into kNormals
};

// The derivative of the smoothed image along unit normal n at pixel q (clamped to the image).
struct Derivatives {
  const Image<float>& smooth;
  const Image<float>& gx;
  const Image<float>& gy;
  float value(glm::ivec2 q) const { return smooth.clamped(q.x, q.y); }
  float along(glm::ivec2 q, glm::vec2 n) const {
    const size_t i = gx.index(std::clamp(q.x, 0, gx.width - 1), std::clamp(q.y, 0, gx.height - 1));
    return gx.pixels[i] * n.x + gy.pixels[i] * n.y;
  }
};

// The tangent's direction for a normal n pointing from dark to light: dark on the left on screen.
int edge_direction(glm::vec2 n) {
  return quantize_direction({n.y, -n.x});
}

// The normal orientation (index into kNormals) nearest the gradient at p, sign-free.
size_t gradient_orientation(const Derivatives& d, glm::ivec2 p) {
  const size_t i = d.gx.index(p.x, p.y);
  float angle = std::atan2(d.gy.pixels[i], d.gx.pixels[i]);  // y down: kNormals[1] = (1, 1) is +45°
  if (angle < 0.0f) angle += glm::pi<float>();
  return size_t(std::lround(angle / (glm::pi<float>() / 4.0f))) % kNormals.size();
}

// The unit normals of kNormals and the steps that cover ±ε along each.
struct Orientations {
  std::array<glm::vec2, 4> unit{};
  std::array<int, 4> reach{};
  explicit Orientations(float separation) {
    for (size_t o = 0; o < kNormals.size(); ++o) {
      unit[o] = glm::normalize(glm::vec2(kNormals[o]));
      reach[o] = std::max(1, int(std::lround(separation / glm::length(glm::vec2(kNormals[o])))));
    }
  }
};

Response respond(const Derivatives& d, glm::ivec2 p, const FeatureLineParams& params,
                 const Orientations& orient) {
  Response best;
  const size_t across = gradient_orientation(d, p);
  for (size_t o = 0; o < kNormals.size(); ++o) {
    const glm::ivec2 step = kNormals[o];
    const glm::vec2 n = orient.unit[o];
    const int reach = orient.reach[o];
    const float centre = d.along(p, n);
    float lowest = centre, highest = centre;  // of the derivative within ±ε
    float rise_before = 0.0f, fall_before = 0.0f, rise_after = 0.0f, fall_after = 0.0f;
    for (int t = 1; t <= reach; ++t) {
      const float before = d.along(p - t * step, n), after = d.along(p + t * step, n);
      lowest = std::min({lowest, before, after});
      highest = std::max({highest, before, after});
      rise_before = std::max(rise_before, before);
      fall_before = std::max(fall_before, -before);
      rise_after = std::max(rise_after, after);
      fall_after = std::max(fall_after, -after);
    }
    // Edge: across the gradient, a monotone step within the cross-section (AND over every sample's sign).
    const float slope = std::abs(centre);
    const bool monotone =
        centre > 0.0f ? lowest >= -params.tolerance * slope : highest <= params.tolerance * slope;
    if (o == across && monotone && slope > best.edge) {
      best.edge = slope;
      best.edge_normal = uint8_t(o);
      best.edge_direction = uint8_t(edge_direction(centre > 0.0f ? n : -n));
    }
    // Line: rising on one side AND falling on the other, the centre the profile's extreme.
    const float here = d.value(p), before = d.value(p - step), after = d.value(p + step);
    const float light = here >= before && here >= after ? std::min(rise_before, fall_after) : 0.0f;
    const float dark = here <= before && here <= after ? std::min(fall_before, rise_after) : 0.0f;
    const float line = std::max(light, dark);
    if (line > best.line) {
      best.line = line;
      best.line_normal = uint8_t(o);
      const int along = quantize_direction({n.y, -n.x});  // 3, 2, 1 or 8 for the four normals
      const bool is_dark = dark >= light;
      best.line_kind = uint8_t(is_dark ? FeatureKind::dark_line : FeatureKind::light_line);
      best.line_direction = uint8_t(is_dark ? along : (along + 3) % 8 + 1);
    }
  }
  return best;
}

// Non-maximum suppression across the curve: the response must not be below either neighbour along the
// normal (and strictly above the one behind, so a plateau keeps one pixel).
bool is_peak(const Image<float>& strength, glm::ivec2 p, glm::ivec2 step) {
  const float s = strength(p.x, p.y);
  const glm::ivec2 a = p + step, b = p - step;
  const float ahead = strength.contains(a.x, a.y) ? strength(a.x, a.y) : 0.0f;
  const float behind = strength.contains(b.x, b.y) ? strength(b.x, b.y) : 0.0f;
  return s >= ahead && s > behind;
}

}  // namespace

glm::ivec2 direction_step(int direction) {
  return kSteps[size_t(std::clamp(direction, 1, 8) - 1)];
}

uint8_t direction_code(int direction) {
  const glm::ivec2 s = direction_step(direction);
  const uint8_t q1 = s.x > 0, q2 = s.x<0, q3 = s.y> 0, q4 = s.y < 0;
  return uint8_t(q1 << 3 | q2 << 2 | q3 << 1 | q4);
}

int quantize_direction(glm::vec2 v) {
  // Counter-clockwise on screen: the angle of (x, −y).
  const float angle = std::atan2(-v.y, v.x);
  const int sector = int(std::lround(angle / (glm::pi<float>() / 4.0f)));
  return (sector + 8) % 8 + 1;
}

FeatureLines feature_lines(const Image<float>& luminance, const FeatureLineParams& params) {
  check(luminance, params);
  const int w = luminance.width, h = luminance.height;
  const Image<float> smooth = gaussian_blur(luminance, params.sigma);
  Image<float> gx(w, h), gy(w, h);
  parallel_for(size_t(h), 0, [&](size_t row) {
    const int y = int(row);
    for (int x = 0; x < w; ++x) {
      gx(x, y) = 0.5f * (smooth.clamped(x + 1, y) - smooth.clamped(x - 1, y));
      gy(x, y) = 0.5f * (smooth.clamped(x, y + 1) - smooth.clamped(x, y - 1));
    }
  });
  const Derivatives derivatives{smooth, gx, gy};
  std::vector<Response> responses(size_t(w) * size_t(h));
  const Orientations orientations(params.separation);
  Image<float> edge(w, h), line(w, h), slope(w, h);
  for (size_t i = 0; i < slope.pixels.size(); ++i) slope.pixels[i] = std::hypot(gx.pixels[i], gy.pixels[i]);
  parallel_for(size_t(h), 0, [&](size_t row) {
    for (int x = 0; x < w; ++x) {
      const size_t i = size_t(row) * size_t(w) + size_t(x);
      responses[i] = respond(derivatives, {x, int(row)}, params, orientations);
      edge.pixels[i] = params.edges ? responses[i].edge : 0.0f;
      line.pixels[i] = params.lines ? responses[i].line : 0.0f;
    }
  });
  FeatureLines result{Image<uint8_t>(w, h), Image<uint8_t>(w, h), Image<float>(w, h)};
  parallel_for(size_t(h), 0, [&](size_t row) {
    for (int x = 0; x < w; ++x) {
      const glm::ivec2 p(x, int(row));
      const size_t i = luminance.index(x, p.y);
      const Response& r = responses[i];
      // An edge lies where the slope peaks across it (the flank of a ridge peaks too, but fails the
      // operator's monotone cross-section, so nothing beside it takes its place).
      const bool has_edge = edge.pixels[i] > params.threshold && is_peak(slope, p, kNormals[r.edge_normal]);
      const bool has_line = line.pixels[i] > params.threshold && is_peak(line, p, kNormals[r.line_normal]);
      if (has_line && (!has_edge || line.pixels[i] >= edge.pixels[i])) {
        result.direction.pixels[i] = r.line_direction;
        result.kind.pixels[i] = r.line_kind;
        result.strength.pixels[i] = line.pixels[i];
      } else if (has_edge) {
        result.direction.pixels[i] = r.edge_direction;
        result.kind.pixels[i] = uint8_t(FeatureKind::edge);
        result.strength.pixels[i] = edge.pixels[i];
      }
    }
  });
  for (uint8_t k : result.kind.pixels) {
    result.edges += k == uint8_t(FeatureKind::edge);
    result.lines += k == uint8_t(FeatureKind::dark_line) || k == uint8_t(FeatureKind::light_line);
  }
  return result;
}

}  // namespace relievo
