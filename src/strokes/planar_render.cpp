#include "strokes/planar_render.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/report.h"
#include "core/rng.h"

namespace relievo {

namespace {

constexpr int kTextureLength = 128;  // texels along the stroke
constexpr int kTextureWidth = 32;    // texels across it
constexpr int kVariants = 4;         // distinct bristle textures
constexpr int kBristles = 14;

float smoothstep(float e0, float e1, float x) {
  const float t = std::clamp((x - e0) / (e1 - e0), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

// A bristle alpha: a rounded-rectangle body (superellipse), streaks of random strength across it, and
// bristles that start and stop at random points, so the ends look dry-brushed.
Image<float> bristle_texture(Rng rng) {
  std::array<float, kBristles> strength{}, head{}, tail{};
  for (int b = 0; b < kBristles; ++b) {
    strength[size_t(b)] = rng.uniform(0.75f, 1.0f);
    head[size_t(b)] = rng.uniform(0.0f, 0.12f);
    tail[size_t(b)] = rng.uniform(0.86f, 1.0f);
  }
  Image<float> t(kTextureLength, kTextureWidth);
  for (int j = 0; j < kTextureWidth; ++j) {
    const float v = (float(j) + 0.5f) / float(kTextureWidth);
    // Bristle profile across the stroke, interpolated between neighbouring bristles.
    const float bv = v * float(kBristles) - 0.5f;
    const int b0 = std::clamp(int(std::floor(bv)), 0, kBristles - 1), b1 = std::min(b0 + 1, kBristles - 1);
    const float f = std::clamp(bv - float(b0), 0.0f, 1.0f);
    const auto mix = [&](const std::array<float, kBristles>& a) { return a[size_t(b0)] * (1.0f - f) + a[size_t(b1)] * f; };
    const float s = mix(strength), h = mix(head), e = mix(tail);
    for (int i = 0; i < kTextureLength; ++i) {
      const float u = (float(i) + 0.5f) / float(kTextureLength);
      const float x = 2.0f * u - 1.0f, y = 2.0f * v - 1.0f;
      const float body = 1.0f - smoothstep(0.8f, 1.0f, std::pow(std::pow(std::abs(x), 4.0f) + std::pow(std::abs(y), 4.0f), 0.25f));
      const float ends = smoothstep(h, h + 0.06f, u) * (1.0f - smoothstep(e - 0.06f, e, u));
      t(i, j) = std::clamp(body * ends * s, 0.0f, 1.0f);
    }
  }
  return t;
}

// A stroke's centre line in frame coordinates: for a pixel, its arc length along the line (measured from
// the line's middle, continued along the end tangents past the ends) and its signed distance across it.
// A straight stroke is the one-segment line through its position along its direction.
class CentreLine {
 public:
  CentreLine(const Stroke& s, glm::vec2 u, float length, float across) {
    if (s.path_points >= 2) {
      points_.assign(s.path.begin(), s.path.begin() + s.path_points);
    } else {
      const float half = 0.5f * std::max(0.0f, length - across);
      points_ = {s.position - u * half, s.position + u * half};
    }
    arc_.assign(points_.size(), 0.0f);
    for (size_t i = 1; i < points_.size(); ++i) arc_[i] = arc_[i - 1] + glm::distance(points_[i - 1], points_[i]);
    lo_ = hi_ = points_.front();
    for (const glm::vec2 p : points_) lo_ = glm::min(lo_, p), hi_ = glm::max(hi_, p);
    const float reach = 0.5f * std::max(length - arc_.back(), 0.0f) + 0.5f * across + 1.0f;
    lo_ -= glm::vec2(reach), hi_ += glm::vec2(reach);
  }

  glm::vec2 lo() const { return lo_; }
  glm::vec2 hi() const { return hi_; }

  // (arc length from the middle, signed distance to the left) of point p.
  glm::vec2 frame(glm::vec2 p) const {
    float best = std::numeric_limits<float>::max();
    glm::vec2 result(0.0f);
    const size_t last = points_.size() - 2;
    for (size_t i = 0; i + 1 < points_.size(); ++i) {
      const glm::vec2 a = points_[i], d = points_[i + 1] - a;
      const float len = glm::length(d);
      if (!(len > 0.0f)) continue;
      const glm::vec2 t = d / len;
      float along = glm::dot(p - a, t);
      // Only the end segments continue past their ends, along their tangent.
      if (i > 0) along = std::max(along, 0.0f);
      if (i < last) along = std::min(along, len);
      const glm::vec2 q = a + t * along;
      const float dist = glm::distance(p, q);
      if (dist < best) {
        best = dist;
        const glm::vec2 n(-t.y, t.x);
        result = {arc_[i] + along - 0.5f * arc_.back(), glm::dot(p - q, n)};
      }
    }
    return result;
  }

 private:
  std::vector<glm::vec2> points_;
  std::vector<float> arc_;
  glm::vec2 lo_{0.0f}, hi_{0.0f};
};

}  // namespace

PlanarRender render_planar(const std::vector<Stroke>& strokes, int width, int height, const PlanarParams& params,
                           uint64_t seed) {
  Stopwatch clock;
  if (width < 0 || height < 0) throw InputError("render_planar: negative canvas size");
  if (!(params.opacity > 0.0f && params.opacity <= 1.0f)) throw InputError("render_planar: opacity must be in (0, 1]");
  if (!(params.min_width_px >= 0.0f) || !(params.jitter >= 0.0f && params.jitter < 1.0f))
    throw InputError("render_planar: min_width_px must be >= 0 and jitter in [0, 1)");
  PlanarRender out;
  out.color = Image<glm::vec3>(width, height, params.background);
  out.alpha = Image<float>(width, height, 0.0f);

  const Rng root(seed, 0xb415);
  std::vector<Image<float>> textures;
  for (int k = 0; k < kVariants; ++k) textures.push_back(bristle_texture(root.split(uint64_t(k))));

  std::vector<uint32_t> order(strokes.size());
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return strokes[a].weight > strokes[b].weight; });

  for (const uint32_t index : order) {
    const Stroke& s = strokes[index];
    const float length = s.length_px(), across = std::max(s.width_px(), params.min_width_px);
    const float dl = glm::length(s.direction);
    if (!(length > 0.0f) || !(dl > 0.0f) || !std::isfinite(length + across + s.position.x + s.position.y)) continue;
    const glm::vec2 u = s.direction / dl;
    // Per-stroke texture and tint from the stroke's own stream, so the result ignores the drawing order.
    Rng rng = root.split(0x100000000ull + index);
    const Image<float>& texture = textures[rng.below(kVariants)];
    const glm::vec3 color = glm::clamp(s.color * (1.0f + rng.uniform(-params.jitter, params.jitter)), 0.0f, 1.0f);
    const CentreLine line(s, u, length, across);
    const int x0 = std::max(0, int(std::floor(line.lo().x))), x1 = std::min(width - 1, int(std::ceil(line.hi().x)));
    const int y0 = std::max(0, int(std::floor(line.lo().y))), y1 = std::min(height - 1, int(std::ceil(line.hi().y)));
    bool drawn = false;
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const glm::vec2 f = line.frame(glm::vec2(float(x) + 0.5f, float(y) + 0.5f));
        const float a = f.x / length + 0.5f, b = f.y / across + 0.5f;
        if (a < 0.0f || a > 1.0f || b < 0.0f || b > 1.0f) continue;
        const float alpha =
            params.opacity * sample_bilinear(texture, {a * float(kTextureLength), b * float(kTextureWidth)});
        if (alpha <= 0.0f) continue;
        glm::vec3& dst = out.color(x, y);
        dst += (color - dst) * alpha;
        float& acc = out.alpha(x, y);
        acc += (1.0f - acc) * alpha;
        drawn = true;
      }
    out.report.strokes_drawn += drawn;
  }
  out.report.ms = clock.elapsed_ms();
  return out;
}

double painted_fraction(const PlanarRender& render, const Image<uint8_t>& mask, float threshold) {
  if (mask.width != render.alpha.width || mask.height != render.alpha.height)
    throw InputError("painted_fraction: mask is " + std::to_string(mask.width) + "x" + std::to_string(mask.height) +
                     " but the render is " + std::to_string(render.alpha.width) + "x" + std::to_string(render.alpha.height));
  size_t covered = 0, painted = 0;
  for (size_t i = 0; i < mask.pixels.size(); ++i) {
    if (mask.pixels[i] == 0) continue;
    ++covered;
    painted += render.alpha.pixels[i] >= threshold;
  }
  return covered == 0 ? 1.0 : double(painted) / double(covered);
}

}  // namespace relievo
