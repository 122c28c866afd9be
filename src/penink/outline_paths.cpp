#include "penink/outline_paths.h"

#include <algorithm>
#include <cmath>

namespace relievo {

namespace {

// One point of a working polyline: position, darkness, contrast.
struct Sample {
  glm::vec2 p;
  float tone, contrast;
};

Sample lerp(const Sample& a, const Sample& b, float t) {
  return {a.p + (b.p - a.p) * t, a.tone + (b.tone - a.tone) * t, a.contrast + (b.contrast - a.contrast) * t};
}

// Evenly spaced samples along the polyline (the closing segment included when closed); the last point
// of an open polyline is kept exactly.
std::vector<Sample> resample(const std::vector<Sample>& in, bool closed, float spacing) {
  std::vector<Sample> out;
  const size_t n = in.size();
  const size_t segments = closed ? n : n - 1;
  float carry = 0.0f;  // arc length from the last output sample to the current segment's start
  out.push_back(in[0]);
  for (size_t i = 0; i < segments; ++i) {
    const Sample &a = in[i], &b = in[(i + 1) % n];
    const float length = glm::length(b.p - a.p);
    float s = spacing - carry;
    for (; s < length; s += spacing) out.push_back(lerp(a, b, s / length));
    carry = length - (s - spacing);
  }
  if (!closed) {
    if (carry < 0.25f * spacing && out.size() > 1) out.pop_back();
    out.push_back(in[n - 1]);
  } else if (out.size() > 1 && carry < 0.25f * spacing) {
    out.pop_back();  // too close to the first sample it closes onto
  }
  return out;
}

// Gaussian smoothing along the samples. Open: positions are reflected through the end points (which stay
// fixed, with their tangents), attributes mirrored; closed: wrapped around.
std::vector<Sample> smooth(const std::vector<Sample>& in, bool closed, float sigma_samples) {
  const int n = int(in.size());
  const int radius = int(std::ceil(3.0f * sigma_samples));
  if (radius < 1 || n < 3) return in;
  std::vector<float> kernel(size_t(radius) + 1);
  for (int k = 0; k <= radius; ++k)
    kernel[size_t(k)] = std::exp(-0.5f * float(k * k) / (sigma_samples * sigma_samples));
  const auto at = [&](int i) -> Sample {
    if (closed) return in[size_t(((i % n) + n) % n)];
    if (i < 0) {
      const Sample& m = in[size_t(std::min(-i, n - 1))];
      return {2.0f * in[0].p - m.p, m.tone, m.contrast};
    }
    if (i >= n) {
      const Sample& m = in[size_t(std::max(2 * (n - 1) - i, 0))];
      return {2.0f * in[size_t(n - 1)].p - m.p, m.tone, m.contrast};
    }
    return in[size_t(i)];
  };
  std::vector<Sample> out(in.size());
  for (int i = 0; i < n; ++i) {
    Sample sum{glm::vec2(0.0f), 0.0f, 0.0f};
    float total = 0.0f;
    for (int k = -radius; k <= radius; ++k) {
      const float g = kernel[size_t(std::abs(k))];
      const Sample s = at(i + k);
      sum.p += g * s.p;
      sum.tone += g * s.tone;
      sum.contrast += g * s.contrast;
      total += g;
    }
    out[size_t(i)] = {sum.p / total, sum.tone / total, sum.contrast / total};
  }
  if (!closed) {
    out.front().p = in.front().p;
    out.back().p = in.back().p;
  }
  return out;
}

// Douglas–Peucker on (x, y, width): marks the points to keep in [first, last].
void simplify(const StrokePath& s, size_t first, size_t last, float tolerance, std::vector<char>* keep) {
  if (last <= first + 1) return;
  const glm::vec3 a(s.points[first], s.widths[first]), b(s.points[last], s.widths[last]);
  const glm::vec3 d = b - a;
  const float length_squared = glm::dot(d, d);
  float worst = -1.0f;
  size_t worst_index = first;
  for (size_t i = first + 1; i < last; ++i) {
    const glm::vec3 p(s.points[i], s.widths[i]);
    const float t =
        length_squared > 0.0f ? std::clamp(glm::dot(p - a, d) / length_squared, 0.0f, 1.0f) : 0.0f;
    const float distance = glm::length(p - (a + t * d));
    if (distance > worst) worst = distance, worst_index = i;
  }
  if (worst <= tolerance) return;
  (*keep)[worst_index] = 1;
  simplify(s, first, worst_index, tolerance, keep);
  simplify(s, worst_index, last, tolerance, keep);
}

StrokePath simplified(const StrokePath& s, float tolerance) {
  const size_t n = s.points.size();
  if (n < 3 || tolerance <= 0.0f) return s;
  std::vector<char> keep(n, 0);
  keep[0] = keep[n - 1] = 1;
  simplify(s, 0, n - 1, tolerance, &keep);
  StrokePath out;
  for (size_t i = 0; i < n; ++i)
    if (keep[i]) {
      out.points.push_back(s.points[i]);
      out.widths.push_back(s.widths[i]);
    }
  return out;
}

float path_length(const StrokePath& s) {
  float total = 0.0f;
  for (size_t i = 1; i < s.points.size(); ++i) total += glm::length(s.points[i] - s.points[i - 1]);
  return total;
}

}  // namespace

float outline_width(float tone, float contrast, const OutlineStyle& style) {
  const float toned =
      1.0f - style.tone_weight * (1.0f - std::min(1.0f, std::max(tone, 0.0f) / style.tone_full));
  const float contrasted =
      1.0f - style.contrast_weight * std::min(1.0f, std::max(contrast, 0.0f) / style.contrast_full);
  return style.width * toned * contrasted;
}

std::vector<StrokePath> outline_strokes(const OutlinePolyline& line, const OutlineStyle& style) {
  if (line.points.size() < 2) return {};
  std::vector<Sample> samples(line.points.size());
  for (size_t i = 0; i < samples.size(); ++i) samples[i] = {line.points[i], line.tone[i], line.contrast[i]};
  samples = resample(samples, line.closed, style.spacing);
  samples = smooth(samples, line.closed, style.smoothing / style.spacing);
  StrokePath path;
  for (const Sample& s : samples) {
    path.points.push_back(s.p);
    path.widths.push_back(outline_width(s.tone, s.contrast, style));
  }
  if (line.closed) {
    path.points.push_back(path.points.front());
    path.widths.push_back(path.widths.front());
  }
  std::vector<StrokePath> result;
  for (StrokePath& piece : split_by_width(path, style.min_width)) {
    if (path_length(piece) < style.min_length) continue;
    result.push_back(simplified(piece, style.simplify));
  }
  return result;
}

}  // namespace relievo
