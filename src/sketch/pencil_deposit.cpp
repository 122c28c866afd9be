// deposit_strokes of pencil.h: tip stamps along each stroke, graphite points in the contact polygon.
#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <glm/gtc/constants.hpp>

#include "core/error.h"
#include "core/parallel.h"
#include "core/rng.h"
#include "sketch/pencil.h"

namespace relievo {

namespace {

constexpr float kFixed = 65536.0f;  // graphite sums in 1/65536 units: exact, order-free
constexpr int kCorners = 6;

// The tip's contact polygon: a slightly irregular hexagon (its corners' radii), turned by `turn`,
// held as six half-planes n·q <= d for sampling by rejection (no trigonometry per point).
struct Tip {
  std::array<glm::vec2, kCorners> normal{};
  std::array<float, kCorners> offset{};
  float reach = 0.0f;  // the largest corner radius: the sampling square's half side
  float mean = 1.0f;   // the mean corner radius

  Tip(float size, Rng& rng) {
    std::array<glm::vec2, kCorners> corner{};
    const float turn = rng.uniform(0.0f, 2.0f * glm::pi<float>());
    float sum = 0.0f;
    for (int k = 0; k < kCorners; ++k) {
      const float r = size * rng.uniform(0.85f, 1.15f),
                  a = turn + 2.0f * glm::pi<float>() * float(k) / kCorners;
      corner[size_t(k)] = r * glm::vec2(std::cos(a), std::sin(a));
      reach = std::max(reach, r);
      sum += r;
    }
    mean = sum / kCorners;
    for (size_t k = 0; k < kCorners; ++k) {  // counter-clockwise corners: outward normals turn right
      const glm::vec2 e = corner[(k + 1) % kCorners] - corner[k];
      normal[k] = glm::normalize(glm::vec2(e.y, -e.x));
      offset[k] = glm::dot(normal[k], corner[k]);
    }
  }
  // A point uniform in the polygon, and its distance from the centre relative to the mean radius.
  glm::vec2 point(Rng& rng, float* rho) const {
    for (;;) {
      const glm::vec2 q = reach * glm::vec2(rng.uniform(-1.0f, 1.0f), rng.uniform(-1.0f, 1.0f));
      bool inside = true;
      for (size_t k = 0; k < kCorners && inside; ++k) inside = glm::dot(normal[k], q) <= offset[k];
      if (!inside) continue;
      *rho = std::min(glm::length(q) / mean, 1.0f);
      return q;
    }
  }
};

float smoothstep(float a, float b, float x) {
  const float t = std::clamp((x - a) / (b - a), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

struct Canvas {
  const Image<float>& paper;
  const Image<float>* follow;
  std::vector<std::atomic<uint32_t>>& sum;
};

// One stroke's stamps; returns the graphite points placed.
size_t draw_stroke(const std::vector<glm::vec2>& line, const StrokeInk& ink, const PencilParams& params,
                   Rng rng, const Canvas& canvas) {
  const Pencil pencil = pencil_of(ink.grade);
  const float size = params.tip * pencil.tip;
  const Tip tip(size, rng);
  std::vector<float> along(line.size(), 0.0f);
  for (size_t i = 1; i < line.size(); ++i) along[i] = along[i - 1] + glm::length(line[i] - line[i - 1]);
  const float length = along.back();
  const int stamps = std::max(1, int(std::ceil(length / (params.spacing * size))));
  const int w = canvas.paper.width, h = canvas.paper.height;
  size_t points = 0, piece = 0;
  const auto follow_at = [&](glm::vec2 p) {
    return canvas.follow->clamped(int(std::floor(p.x)), int(std::floor(p.y)));
  };
  const float middle = canvas.follow ? std::max(follow_at(0.5f * (line.front() + line.back())), 1e-3f) : 1.0f;
  for (int s = 0; s <= stamps; ++s) {
    const float t = float(s) / float(stamps), at = t * length;
    while (piece + 2 < line.size() && along[piece + 1] < at) ++piece;
    const float span = std::max(along[piece + 1] - along[piece], 1e-6f);
    const glm::vec2 centre =
        glm::mix(line[piece], line[piece + 1], std::clamp((at - along[piece]) / span, 0.0f, 1.0f));
    // Pressure rises over the start and decays over the end (the paper's decay strokes).
    const float ramp = std::min(params.taper_start > 0.0f ? t / params.taper_start : 1.0f,
                                params.taper_end > 0.0f ? (1.0f - t) / params.taper_end : 1.0f);
    const float pressure = ink.pressure * std::clamp(0.15f + 0.85f * ramp, 0.0f, 1.0f);
    const float contact = 1.0f - pencil.reach * pressure;  // paper above this height is touched
    // Fractional density by conditional probability: ⌊D⌋ points surely, one more with p = D − ⌊D⌋.
    const float density =
        ink.density * (canvas.follow ? std::clamp(follow_at(centre) / middle, 0.0f, 1.5f) : 1.0f);
    const int n = int(density) + int(rng.uniform() < density - std::floor(density));
    for (int k = 0; k < n; ++k) {
      float rho = 0.0f;
      const glm::vec2 p = centre + tip.point(rng, &rho);
      const int x = int(std::floor(p.x)), y = int(std::floor(p.y));
      if (x < 0 || y < 0 || x >= w || y >= h) continue;
      const size_t i = size_t(y) * size_t(w) + size_t(x);
      const float caught = 0.2f + 0.8f * smoothstep(contact - 0.25f, contact + 0.2f, canvas.paper.pixels[i]);
      const float amount = pencil.deposit * pressure * (1.0f - 0.6f * rho * rho) * caught;
      canvas.sum[i].fetch_add(uint32_t(std::lround(amount * kFixed)), std::memory_order_relaxed);
      ++points;
    }
  }
  return points;
}

}  // namespace

Image<float> deposit_strokes(const std::vector<std::vector<glm::vec2>>& strokes,
                             const std::vector<StrokeInk>& inks, const Image<float>& paper,
                             const PencilParams& params, uint64_t seed, const Image<float>* follow,
                             size_t* points) {
  if (strokes.size() != inks.size()) throw InputError("deposit: strokes and inks differ in number");
  if (!(params.tip >= 0.3f && params.tip <= 16.0f) || !(params.spacing > 0.0f && params.spacing <= 4.0f) ||
      !(params.taper_start >= 0.0f && params.taper_start <= 1.0f) ||
      !(params.taper_end >= 0.0f && params.taper_end <= 1.0f))
    throw InputError("deposit: a pencil parameter lies outside its range");
  std::vector<std::atomic<uint32_t>> sum(paper.pixels.size());
  for (auto& s : sum) s.store(0, std::memory_order_relaxed);
  if (follow && (follow->width != paper.width || follow->height != paper.height))
    throw InputError("deposit: the tone guide differs in size from the paper");
  const Canvas canvas{paper, follow, sum};
  const Rng base(seed, 0xd3b051);
  std::atomic<size_t> placed{0};
  constexpr size_t kBatch = 64;
  parallel_for((strokes.size() + kBatch - 1) / kBatch, 0, [&](size_t batch) {
    size_t local = 0;
    for (size_t k = batch * kBatch; k < std::min(strokes.size(), (batch + 1) * kBatch); ++k)
      if (strokes[k].size() >= 2 && inks[k].density > 0.0f && inks[k].pressure > 0.0f)
        local += draw_stroke(strokes[k], inks[k], params, base.split(k), canvas);
    placed.fetch_add(local, std::memory_order_relaxed);
  });
  Image<float> graphite(paper.width, paper.height);
  for (size_t i = 0; i < sum.size(); ++i)
    graphite.pixels[i] = float(sum[i].load(std::memory_order_relaxed)) / kFixed;
  if (points) *points = placed.load();
  return graphite;
}

}  // namespace relievo
