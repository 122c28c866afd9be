#include "sketch/pencil.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/error.h"
#include "core/parallel.h"
#include "core/rng.h"

namespace relievo {

std::string pencil_name(int grade) {
  grade = std::clamp(grade, 0, kPencilGrades - 1);
  if (grade < 8) return std::to_string(9 - grade) + "H";
  if (grade == 8) return "H";
  if (grade == 9) return "F";
  if (grade == 10) return "HB";
  if (grade == 11) return "B";
  return std::to_string(grade - 10) + "B";
}

Pencil pencil_of(int grade) {
  Pencil p;
  p.grade = std::clamp(grade, 0, kPencilGrades - 1);
  const float t = float(p.grade) / float(kPencilGrades - 1);
  p.graphite = 0.41f + 0.49f * t;
  p.clay = 0.53f - 0.48f * t;
  // Graphite marks, clay only binds it (and polishes the paper): the mark grows with the graphite and
  // falls with the clay.
  p.deposit = 0.26f * p.graphite * (1.0f - 0.8f * p.clay);
  p.reach = 0.3f + 0.5f * t;  // wax and graphite soften the lead, which then fills the valleys
  p.tip = 0.8f + 0.45f * t;
  return p;
}

namespace {

uint64_t mix(uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

// A value in [0, 1) per lattice point of an octave.
float lattice(uint64_t seed, int octave, int x, int y) {
  const uint64_t key =
      mix(seed ^ mix(uint64_t(octave) << 48 ^ uint64_t(uint32_t(x)) << 24 ^ uint64_t(uint32_t(y))));
  return float(key >> 40) * (1.0f / 16777216.0f);
}

float value_noise(uint64_t seed, int octave, glm::vec2 p) {
  const glm::vec2 f = glm::floor(p), t = p - f, s = t * t * (3.0f - 2.0f * t);
  const int x = int(f.x), y = int(f.y);
  const float a = lattice(seed, octave, x, y), b = lattice(seed, octave, x + 1, y);
  const float c = lattice(seed, octave, x, y + 1), d = lattice(seed, octave, x + 1, y + 1);
  return (a + (b - a) * s.x) * (1.0f - s.y) + (c + (d - c) * s.x) * s.y;
}

}  // namespace

Image<float> paper_height(int width, int height, const PaperParams& params, uint64_t seed) {
  if (width < 1 || height < 1 || !(params.grain >= 0.5f && params.grain <= 16.0f) ||
      !(params.roughness >= 0.0f && params.roughness <= 1.0f))
    throw InputError("paper: size or parameters out of range");
  Image<float> paper(width, height);
  const uint64_t key = mix(seed ^ 0x9a9e5ull);
  constexpr std::array<float, 3> kAmplitude = {0.6f, 0.3f, 0.1f};
  parallel_for(size_t(height), 0, [&](size_t row) {
    for (int x = 0; x < width; ++x) {
      float h = 0.0f, spacing = params.grain;
      for (int o = 0; o < 3; ++o, spacing *= 2.0f) {
        // Fibres: each octave stretched 1.6 × along x.
        const glm::vec2 p(float(x) / (1.6f * spacing), float(row) / spacing);
        h += kAmplitude[size_t(o)] * value_noise(key, o, p);
      }
      paper(x, int(row)) = std::clamp(0.5f + params.roughness * 1.6f * (h - 0.5f), 0.0f, 1.0f);
    }
  });
  return paper;
}

float stroke_intensity(float source, float alpha, const LightParams& p) {
  const float light = p.light * (p.shape + std::abs(std::cos(alpha))) / (1.0f + p.shape);
  return (1.0f - p.blend) * light + p.blend * source;
}

Image<float> paper_picture(const Image<float>& graphite, const Image<float>& paper) {
  Image<float> picture(graphite.width, graphite.height);
  for (size_t i = 0; i < picture.pixels.size(); ++i)
    picture.pixels[i] = (0.94f + 0.06f * paper.pixels[i]) * std::exp(-graphite.pixels[i]);
  return picture;
}

void wipe(Image<float>* graphite, const std::vector<glm::vec2>& contacts, float radius, float amount) {
  Image<float>& g = *graphite;
  const int r = std::max(1, int(std::lround(radius)));
  std::vector<float> low(size_t(2 * r + 1) * size_t(2 * r + 1));
  for (const glm::vec2& c : contacts) {
    const int cx = int(c.x), cy = int(c.y);
    for (int dy = -r; dy <= r; ++dy)  // the 5 × 5 low-pass of the patch, before it changes
      for (int dx = -r; dx <= r; ++dx) {
        float sum = 0.0f;
        for (int j = -2; j <= 2; ++j)
          for (int i = -2; i <= 2; ++i) sum += g.clamped(cx + dx + i, cy + dy + j);
        low[size_t(dy + r) * size_t(2 * r + 1) + size_t(dx + r)] = sum / 25.0f;
      }
    for (int dy = -r; dy <= r; ++dy)
      for (int dx = -r; dx <= r; ++dx) {
        if (!g.contains(cx + dx, cy + dy)) continue;
        const float weight = amount * (1.0f - std::abs(float(dx)) / float(r + 1)) *
                             (1.0f - std::abs(float(dy)) / float(r + 1));
        float& v = g(cx + dx, cy + dy);
        v += weight * (low[size_t(dy + r) * size_t(2 * r + 1) + size_t(dx + r)] - v);
      }
  }
}

}  // namespace relievo
