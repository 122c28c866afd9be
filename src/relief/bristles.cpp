#include "relief/bristles.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace relievo {

namespace {

// A well-mixed 32-bit hash of a key and a bristle index (splitmix-style finaliser).
uint32_t mix(uint32_t key, int32_t index, uint32_t salt) {
  uint64_t z = (uint64_t(key) << 32) ^ uint64_t(uint32_t(index)) ^ (uint64_t(salt) * 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return uint32_t((z ^ (z >> 31)) >> 32);
}

float unit(uint32_t bits) { return float(bits >> 8) * (1.0f / 16777216.0f); }

float smoothstep(float a, float b, float x) {
  const float t = std::clamp((x - a) / (b - a), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

// The mean of the ridge profile over a stroke, so that marks move paint around rather than add or
// remove it: parabolic ridges 0.6 spacing wide each side, loads uniform in [1 − jitter, 1].
float mean_ridge(const BrushMarks& m) {
  return (1.0f - 1.0f / (0.36f * 12.0f)) * (1.0f - 0.5f * m.load_jitter);
}

}  // namespace

void validate_brush_marks(const BrushMarks& m) {
  const auto in01 = [](float v) { return v >= 0.0f && v <= 1.0f; };
  if (!(m.bristle_spacing > 0.0f) || !std::isfinite(m.bristle_spacing))
    throw InputError("brush marks: bristle_spacing must be > 0");
  if (!in01(m.spacing_jitter) || !in01(m.ridge_depth) || !in01(m.load_jitter) || !in01(m.tail) ||
      !in01(m.streaks) || !in01(m.plateau))
    throw InputError("brush marks: spacing_jitter, ridge_depth, load_jitter, tail, streaks and plateau must be in [0, 1]");
  if (!(m.start_load >= 0.0f) || !(m.edge_ridge >= 0.0f) || !std::isfinite(m.start_load + m.edge_ridge))
    throw InputError("brush marks: start_load and edge_ridge must be >= 0");
}

float bristle_profile(const BrushMarks& m, uint32_t key, float across, float t) {
  const float s = m.bristle_spacing;
  const float offset = unit(mix(key, -1, 1)) * s;
  const int32_t k0 = int32_t(std::floor((across + offset) / s));
  float ridge = 0.0f;
  for (int32_t k = k0 - 1; k <= k0 + 1; ++k) {
    const float centre = (float(k) + 0.5f + 0.5f * m.spacing_jitter * (unit(mix(key, k, 2)) * 2.0f - 1.0f)) * s - offset;
    const float load = 1.0f - m.load_jitter * unit(mix(key, k, 3));
    // A bristle runs dry somewhere in the tail, sooner the less paint it holds.
    // The paint thins out over a good part of the length (a sudden end would be a step across the stroke).
    const float dry = 1.0f - m.tail * (0.4f + 0.6f * unit(mix(key, k, 4))) * (1.5f - load);
    const float wet = 1.0f - 0.85f * smoothstep(dry - 0.1f, dry + 0.35f, t);
    const float d = (across - centre) / (0.6f * s);
    ridge = std::max(ridge, load * wet * std::max(0.0f, 1.0f - d * d));
  }
  return ridge;
}

BrushSample brush_sample(const BrushMarks& m, const Footprint& f, glm::vec2 xy, float own_height, float crest,
                         float cell) {
  BrushSample out;
  out.height = own_height;
  const FootprintFrame frame = footprint_frame(f, xy);
  out.tangent = frame.tangent;
  if (!m.enabled || !(own_height > 0.0f)) return out;
  const float t = frame.length > 0.0f ? std::clamp(frame.along / frame.length, 0.0f, 1.0f) : 0.5f;
  // Ridges finer than two field pixels fade out rather than alias.
  const float resolved = std::clamp(m.bristle_spacing / std::max(cell, 1e-9f) - 1.0f, 0.0f, 1.0f);
  const float depth = m.ridge_depth * resolved;
  const float ridge = bristle_profile(m, f.key, frame.across, t);
  const float mean = mean_ridge(m);
  const float bristles = (1.0f - depth + depth * ridge) / (1.0f - depth + depth * mean);
  // More paint where the stroke starts: 1 + start_load at t = 0 down to 1 − start_load / 2 at the end
  // (mean 1 over the length).
  const float load = 1.0f + m.start_load * ((1.0f - t) * (1.0f - t) * 1.5f - 0.5f);
  float height = own_height;
  if (m.plateau > 0.0f && crest > 0.0f) {
    const float cap = m.plateau * crest;
    const float edge = std::abs(frame.across) / std::max(f.half_width, 1e-9f);
    const float ridge_edge = std::exp(-0.5f * std::pow((edge - 0.82f) / 0.07f, 2.0f));
    height = std::min(height, cap) + m.edge_ridge * cap * ridge_edge * smoothstep(0.0f, 0.25f * cap, height);
  }
  out.height = std::max(0.0f, height * load * bristles);
  out.color_scale = 1.0f + m.streaks * resolved * 2.0f * (ridge - mean);
  return out;
}

}  // namespace relievo
