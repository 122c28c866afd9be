#include "strokes/shape_strokes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <optional>
#include <string>

#include "core/error.h"
#include "core/report.h"
#include "core/srgb.h"

namespace relievo {

namespace {

template <class T>
void require_layer(const Image<T>& layer, const Canvas& canvas, const char* name) {
  if (layer.width != canvas.width || layer.height != canvas.height || layer.empty())
    throw InputError("canvas", std::string("the ") + name + " layer is missing or not " + std::to_string(canvas.width) +
                                   "x" + std::to_string(canvas.height));
}

void validate(const Canvas& canvas, const ShapeParams& p) {
  require_layer(canvas.object_id, canvas, "object_id");
  require_layer(canvas.target, canvas, "target");
  require_layer(canvas.silhouette_distance, canvas, "silhouette_distance");
  require_layer(canvas.tangent, canvas, "tangent");
  if (p.curved) require_layer(canvas.silhouette, canvas, "silhouette");
  if (p.color == ColorSource::albedo) require_layer(canvas.albedo, canvas, "albedo");
  if (p.direction == DirectionSource::curvature) require_layer(canvas.principal_direction, canvas, "principal_direction");
  if (p.blur_radius > 0.0f) require_layer(canvas.detail, canvas, "detail");
  if (!(p.weight_epsilon > 0.0f)) throw InputError("shape_strokes: weight_epsilon must be > 0");
  if (!(p.size_min > 0.0f) || !(p.size_max >= p.size_min)) throw InputError("shape_strokes: need 0 < size_min <= size_max");
  if (!(p.length_max >= 0.5f && p.length_max <= 1.0f)) throw InputError("shape_strokes: length_max must be in [0.5, 1]");
  if (!(p.gradient_full > 0.0f)) throw InputError("shape_strokes: gradient_full must be > 0");
  if (p.direction_window < 0 || p.direction_window > 32) throw InputError("shape_strokes: direction_window must be in [0, 32]");
  if (!(p.blur_radius >= 0.0f) || p.blur_radius > 1024.0f) throw InputError("shape_strokes: blur_radius must be in [0, 1024]");
  if (p.color_samples_across < 1 || p.color_samples_across > 9)
    throw InputError("shape_strokes: color_samples_across must be in [1, 9]");
  if (p.curved && (p.streamline.steps < 2 || p.streamline.steps > kStrokePathPoints - 1))
    throw InputError("shape_strokes: streamline steps must be in [2, " + std::to_string(kStrokePathPoints - 1) + "]");
  if (!(p.streamline.max_turn_degrees > 0.0f && p.streamline.max_turn_degrees <= 180.0f))
    throw InputError("shape_strokes: streamline max_turn_degrees must be in (0, 180]");
}

// An axis as its doubled-angle vector (cos 2θ, sin 2θ)·|v|²: opposite signs map to the same vector, so
// sums average axes without caring which way each points.
glm::vec2 doubled(glm::vec2 v) { return {v.x * v.x - v.y * v.y, 2.0f * v.x * v.y}; }

// Back from a doubled-angle sum to a unit axis; zero when the sum is (nearly) zero.
glm::vec2 halved(glm::vec2 d) {
  const float length = glm::length(d);
  if (!(length > 1e-12f)) return glm::vec2(0.0f);
  const float c = d.x / length;
  const float x = std::sqrt(std::max(0.0f, 0.5f * (1.0f + c)));
  const float y = std::sqrt(std::max(0.0f, 0.5f * (1.0f - c)));
  return canonical_axis({x, d.y >= 0.0f ? y : -y});
}

// Summed-area table of colour × coverage and coverage, for the detail-masked blur.
struct ColorIntegral {
  int width = 0, height = 0;
  std::vector<glm::dvec4> sums;  // (width + 1) × (height + 1)

  ColorIntegral(const Image<glm::vec3>& color, const Image<int32_t>& object_id)
      : width(color.width), height(color.height), sums(size_t(width + 1) * size_t(height + 1), glm::dvec4(0.0)) {
    for (int y = 0; y < height; ++y) {
      glm::dvec4 row(0.0);
      for (int x = 0; x < width; ++x) {
        if (object_id(x, y) != kBackground) row += glm::dvec4(glm::dvec3(color(x, y)), 1.0);
        at(x + 1, y + 1) = at(x + 1, y) + row;
      }
    }
  }
  glm::dvec4& at(int x, int y) { return sums[size_t(y) * size_t(width + 1) + size_t(x)]; }
  const glm::dvec4& at(int x, int y) const { return sums[size_t(y) * size_t(width + 1) + size_t(x)]; }
  // Sum over the box [x - r, x + r] × [y - r, y + r] clipped to the image.
  glm::dvec4 box(int x, int y, int r) const {
    const int x0 = std::max(0, x - r), y0 = std::max(0, y - r);
    const int x1 = std::min(width, x + r + 1), y1 = std::min(height, y + r + 1);
    return at(x1, y1) - at(x0, y1) - at(x1, y0) + at(x0, y0);
  }
};

class Shaper {
 public:
  Shaper(const Canvas& canvas, const ShapeParams& params) : canvas_(canvas), params_(params) {
    luminance_ = Image<float>(canvas.width, canvas.height);
    for (size_t i = 0; i < luminance_.pixels.size(); ++i) luminance_.pixels[i] = luminance(canvas.target.pixels[i]);
    if (params.blur_radius > 0.0f) blur_.emplace(color_layer(), canvas.object_id);
    const int r = params.direction_window;
    const float sigma = std::max(1.0f, 0.5f * float(r));
    for (int j = -r; j <= r; ++j)
      for (int i = -r; i <= r; ++i) window_weight_.push_back(std::exp(-float(i * i + j * j) / (2.0f * sigma * sigma)));
  }

  Stroke shape(const Seed& seed, size_t* fallbacks) const {
    const int x = std::clamp(int(std::floor(seed.position.x)), 0, canvas_.width - 1);
    const int y = std::clamp(int(std::floor(seed.position.y)), 0, canvas_.height - 1);
    Stroke s;
    s.position = seed.position;
    s.object = canvas_.object_id(x, y);
    s.detail = seed.detail;
    s.direction = direction(seed.position, x, y, s.object, fallbacks);
    s.weight = 1.0f / (params_.weight_epsilon + std::max(0.0f, sample_bilinear(canvas_.silhouette_distance, seed.position)));
    const glm::vec2 g = luminance_gradient(x, y, s.object);
    const float t = std::min(1.0f, glm::length(g) / params_.gradient_full);
    s.length = 0.5f + (params_.length_max - 0.5f) * t;
    s.width = 1.0f - s.length;
    s.size = params_.size_max + (params_.size_min - params_.size_max) * std::clamp(seed.detail, 0.0f, 1.0f);
    s.depth = canvas_.depth.empty() ? 0.0f : canvas_.depth(x, y);
    if (!std::isfinite(s.depth)) s.depth = 0.0f;
    if (params_.curved) trace_path(&s);
    s.color = footprint_color(s, x, y);
    return s;
  }

 private:
  const Image<glm::vec3>& color_layer() const {
    return params_.color == ColorSource::albedo ? canvas_.albedo : canvas_.target;
  }

  bool same_object(int x, int y, int32_t object) const {
    return canvas_.object_id.contains(x, y) && canvas_.object_id(x, y) == object;
  }

  // Sign-blind bilinear interpolation of an axis field at p over the pixels of `object`.
  glm::vec2 axis_bilinear(const Image<glm::vec2>& field, glm::vec2 p, int32_t object) const {
    const float fx = p.x - 0.5f, fy = p.y - 0.5f;
    const int x0 = int(std::floor(fx)), y0 = int(std::floor(fy));
    const float tx = fx - float(x0), ty = fy - float(y0);
    glm::vec2 sum(0.0f);
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i) {
        const int x = x0 + i, y = y0 + j;
        if (!same_object(x, y, object)) continue;
        const float w = (i ? tx : 1.0f - tx) * (j ? ty : 1.0f - ty);
        sum += w * doubled(field(x, y));
      }
    return halved(sum);
  }

  // Sign-blind average of an axis field over a (2r+1)² window of `object` pixels.
  glm::vec2 axis_window(const Image<glm::vec2>& field, int x, int y, int r, int32_t object) const {
    glm::vec2 sum(0.0f);
    for (int j = y - r; j <= y + r; ++j)
      for (int i = x - r; i <= x + r; ++i)
        if (same_object(i, j, object)) sum += doubled(field(i, j));
    return halved(sum);
  }

  // Central-difference luminance gradient at a pixel, using only pixels of the same object.
  glm::vec2 luminance_gradient(int x, int y, int32_t object) const {
    const float c = luminance_(x, y);
    const auto at = [&](int i, int j) { return same_object(i, j, object) ? luminance_(i, j) : c; };
    return {0.5f * (at(x + 1, y) - at(x - 1, y)), 0.5f * (at(x, y + 1) - at(x, y - 1))};
  }

  // Sign-blind, Gaussian-weighted average of an axis field over the direction window around (x, y),
  // restricted to `object`; the bilinear value at p when the window is 0.
  glm::vec2 axis_smoothed(const Image<glm::vec2>& field, glm::vec2 p, int x, int y, int32_t object) const {
    const int r = params_.direction_window;
    if (r == 0) return axis_bilinear(field, p, object);
    glm::vec2 sum(0.0f);
    for (int j = -r; j <= r; ++j)
      for (int i = -r; i <= r; ++i)
        if (same_object(x + i, y + j, object))
          sum += window_weight_[size_t((j + r) * (2 * r + 1) + (i + r))] * doubled(field(x + i, y + j));
    return halved(sum);
  }

  glm::vec2 direction(glm::vec2 p, int x, int y, int32_t object, size_t* fallbacks) const {
    glm::vec2 axis(0.0f);
    if (params_.direction == DirectionSource::gradient) {
      // Structure tensor of the luminance gradient; the stroke runs along the edge, across the gradient.
      glm::vec2 sum(0.0f);
      const int r = std::max(1, params_.direction_window);
      for (int j = y - r; j <= y + r; ++j)
        for (int i = x - r; i <= x + r; ++i)
          if (same_object(i, j, object)) sum += doubled(luminance_gradient(i, j, object));
      const glm::vec2 across = halved(sum);
      if (glm::length(sum) > 1e-10f) axis = canonical_axis({-across.y, across.x});
    } else if (params_.direction == DirectionSource::curvature) {
      axis = axis_smoothed(canvas_.principal_direction, p, x, y, object);
    }
    if (params_.direction != DirectionSource::contour && axis == glm::vec2(0.0f)) ++*fallbacks;
    if (axis == glm::vec2(0.0f)) axis = axis_smoothed(canvas_.tangent, p, x, y, object);
    if (axis == glm::vec2(0.0f)) axis = axis_window(canvas_.tangent, x, y, 2, object);
    if (axis == glm::vec2(0.0f) && !canvas_.distance_gradient.empty()) {
      const glm::vec2 g = axis_window(canvas_.distance_gradient, x, y, 2, object);
      axis = canonical_axis({-g.y, g.x});
    }
    if (axis == glm::vec2(0.0f)) axis = {1.0f, 0.0f};
    return axis;
  }

  // The centre line: a streamline of the stroke's own direction field, which the footprint then follows.
  void trace_path(Stroke* s) const {
    const float segment = std::max(0.0f, s->length_px() - s->width_px());
    if (segment < 0.5f) return;  // a round dab: nothing to follow
    const int32_t object = s->object;
    size_t ignored = 0;
    const AxisField field = [&](glm::vec2 p) {
      const int px = int(std::floor(p.x)), py = int(std::floor(p.y));
      if (!same_object(px, py, object)) return glm::vec2(0.0f);
      return direction(p, px, py, object, &ignored);
    };
    const StepTest stays = [&](glm::vec2 a, glm::vec2 b) {
      const int n = std::max(1, int(std::ceil(glm::distance(a, b))));
      for (int k = 1; k <= n; ++k) {
        const glm::vec2 q = glm::mix(a, b, float(k) / float(n));
        const int px = int(std::floor(q.x)), py = int(std::floor(q.y));
        if (!same_object(px, py, object) || canvas_.silhouette(px, py)) return false;
      }
      return true;
    };
    const Streamline line = trace_streamline(s->position, s->direction, segment, field, stays, params_.streamline);
    if (line.count < 2) {
      s->path_points = 0;
      s->length = s->width;  // stuck between silhouettes: a dab as long as it is wide
      return;
    }
    s->path_points = uint8_t(line.count);
    std::copy(line.points.begin(), line.points.begin() + line.count, s->path.begin());
    s->length = std::max(s->width, s->width + line.length / s->size);
    const glm::vec2 chord = line.points[size_t(line.count - 1)] - line.points[0];
    if (glm::length(chord) > 1e-6f) s->direction = canonical_axis(chord);
  }

  // The mean colour over the footprint: every centre-line point and points across the width through it.
  glm::vec3 footprint_color(const Stroke& s, int x, int y) const {
    std::array<glm::vec2, kStrokePathPoints> line{};
    int count = s.path_points;
    if (count >= 2) {
      std::copy(s.path.begin(), s.path.begin() + count, line.begin());
    } else {
      const glm::vec2 half = 0.5f * std::max(0.0f, s.length_px() - s.width_px()) * s.direction;
      line[0] = s.position - half, line[1] = s.position, line[2] = s.position + half;
      count = 3;
    }
    const int across = params_.color_samples_across;
    glm::vec3 sum(0.0f);
    int samples = 0;
    for (int k = 0; k < count; ++k) {
      const glm::vec2 tangent = line[size_t(std::min(k + 1, count - 1))] - line[size_t(std::max(k - 1, 0))];
      const float length = glm::length(tangent);
      const glm::vec2 u = length > 1e-6f ? tangent / length : s.direction;
      const glm::vec2 normal(-u.y, u.x);
      for (int j = 0; j < across; ++j) {
        const float offset = across == 1 ? 0.0f : (float(j) / float(across - 1) - 0.5f) * 0.8f * s.width_px();
        const glm::vec2 q = line[size_t(k)] + offset * normal;
        const int px = int(std::floor(q.x)), py = int(std::floor(q.y));
        if (!same_object(px, py, s.object)) continue;
        sum += color(px, py, s.detail);
        ++samples;
      }
    }
    return samples > 0 ? sum / float(samples) : color(x, y, s.detail);
  }

  glm::vec3 color(int x, int y, float detail) const {
    const glm::vec3 own = color_layer()(x, y);
    if (!blur_) return own;
    const float radius = params_.blur_radius * (1.0f - std::clamp(detail, 0.0f, 1.0f));
    if (radius < 0.5f) return own;
    // Two nested boxes (r and r/2) weigh the centre more, a cheap step toward a Gaussian.
    const glm::dvec4 sum = blur_->box(x, y, int(std::lround(radius))) + blur_->box(x, y, int(std::lround(radius * 0.5f)));
    return sum.w > 0.0 ? glm::vec3(glm::dvec3(sum) / sum.w) : own;
  }

  const Canvas& canvas_;
  const ShapeParams& params_;
  Image<float> luminance_;
  std::optional<ColorIntegral> blur_;
  std::vector<float> window_weight_;  // Gaussian weights of the direction window, row-major
};

}  // namespace

glm::vec2 canonical_axis(glm::vec2 axis) {
  const float length = glm::length(axis);
  if (!(length > 0.0f)) return glm::vec2(0.0f);
  axis /= length;
  if (axis.x < 0.0f || (axis.x == 0.0f && axis.y < 0.0f)) axis = -axis;
  return axis;
}

float axis_angle_degrees(glm::vec2 a, glm::vec2 b) {
  const float la = glm::length(a), lb = glm::length(b);
  if (!(la > 0.0f) || !(lb > 0.0f)) return 90.0f;
  const float c = std::min(1.0f, std::abs(glm::dot(a, b)) / (la * lb));
  return std::acos(c) * 180.0f / std::numbers::pi_v<float>;
}

ShapeResult shape_strokes(const Canvas& canvas, const std::vector<Seed>& seeds, const ShapeParams& params) {
  Stopwatch clock;
  validate(canvas, params);
  ShapeResult result;
  const Shaper shaper(canvas, params);
  result.strokes.reserve(seeds.size());
  for (const Seed& seed : seeds) result.strokes.push_back(shaper.shape(seed, &result.report.fallback_directions));
  result.report.strokes = result.strokes.size();
  result.report.ms = clock.elapsed_ms();
  return result;
}

}  // namespace relievo
