#include "penink/ink.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace relievo {

namespace {

constexpr float kTwoPi = 2.0f * std::numbers::pi_v<float>;

glm::vec2 side_of(const std::vector<InkSample>& s, size_t i) {
  const glm::vec2 a = s[i > 0 ? i - 1 : i].pixel, b = s[i + 1 < s.size() ? i + 1 : i].pixel;
  const glm::vec2 d = b - a;
  const float length = glm::length(d);
  return length > 0.0f ? glm::vec2(-d.y, d.x) / length : glm::vec2(0.0f);
}

// The samples with the wave and the thickness variation applied.
std::vector<InkSample> varied(const std::vector<InkSample>& samples, const InkStyle& style, Rng& rng) {
  std::vector<InkSample> out = samples;
  const float phase = rng.uniform(0.0f, kTwoPi), phase2 = rng.uniform(0.0f, kTwoPi);
  const float length2 = style.wave_length * rng.uniform(0.6f, 1.4f);
  float arc = 0.0f;
  for (size_t i = 0; i < samples.size(); ++i) {
    if (i > 0) arc += glm::length(samples[i].pixel - samples[i - 1].pixel);
    out[i].pixel += side_of(samples, i) * (style.waviness * std::sin(kTwoPi * arc / style.wave_length + phase));
    out[i].thickness *= 1.0f + style.thickness_jitter * std::sin(kTwoPi * arc / length2 + phase2);
  }
  return out;
}

// Samples at most one pixel apart where a dashed piece may begin or end.
std::vector<InkSample> densified(const std::vector<InkSample>& s, float thickness_min) {
  std::vector<InkSample> out;
  for (size_t i = 0; i < s.size(); ++i) {
    if (i > 0) {
      const bool thin = (s[i - 1].thickness > 0.0f && s[i - 1].thickness < thickness_min) ||
                        (s[i].thickness > 0.0f && s[i].thickness < thickness_min);
      const int pieces = thin ? int(std::ceil(glm::length(s[i].pixel - s[i - 1].pixel))) : 1;
      for (int k = 1; k < pieces; ++k) {
        const float t = float(k) / float(pieces);
        out.push_back({glm::mix(s[i - 1].pixel, s[i].pixel, t), glm::mix(s[i - 1].thickness, s[i].thickness, t)});
      }
    }
    out.push_back(s[i]);
  }
  return out;
}

}  // namespace

std::vector<StrokePath> ink_strokes(const std::vector<InkSample>& samples, const InkStyle& style, Rng& rng) {
  std::vector<StrokePath> strokes;
  if (samples.size() < 2) return strokes;
  const std::vector<InkSample> s = densified(varied(samples, style, rng), style.thickness_min);
  StrokePath piece;
  const auto close = [&] {
    if (piece.points.size() >= 2) strokes.push_back(std::move(piece));
    piece = StrokePath{};
  };
  float phase = rng.uniform();
  bool dashing = false;  // the open piece is a dash
  for (size_t i = 0; i < s.size(); ++i) {
    if (i > 0) phase += glm::length(s[i].pixel - s[i - 1].pixel) / style.dash_period;
    const float t = s[i].thickness;
    float width = 0.0f;
    if (t >= style.thickness_min)
      width = t;
    else if (t > 0.0f && phase - std::floor(phase) < t / style.thickness_min)
      width = style.thickness_min;
    if (width <= 0.0f) {
      // A dash runs on to the sample where its phase ends, so that it is as long as its share of the period.
      if (dashing && !piece.points.empty()) {
        piece.points.push_back(s[i].pixel);
        piece.widths.push_back(style.thickness_min);
      }
      close();
      dashing = false;
      continue;
    }
    dashing = t < style.thickness_min;
    // A piece changes between solid and dashed at the threshold; keep the join continuous.
    piece.points.push_back(s[i].pixel);
    piece.widths.push_back(width);
  }
  close();
  return strokes;
}

std::vector<StrokePath> broken_strokes(const std::vector<StrokePath>& strokes, float piece_min, float piece_max,
                                       float gap_min, float gap_max, Rng& rng) {
  std::vector<StrokePath> out;
  for (const StrokePath& stroke : strokes) {
    bool drawing = true;
    float left = rng.uniform(piece_min, piece_max) * rng.uniform();
    StrokePath piece;
    for (size_t i = 0; i < stroke.points.size(); ++i) {
      if (i > 0) left -= glm::length(stroke.points[i] - stroke.points[i - 1]);
      if (left <= 0.0f) {
        drawing = !drawing;
        left = drawing ? rng.uniform(piece_min, piece_max) : rng.uniform(gap_min, gap_max);
        if (drawing) {
          piece = StrokePath{};
        } else {
          piece.points.push_back(stroke.points[i]);
          piece.widths.push_back(stroke.widths[i]);
          if (piece.points.size() >= 2) out.push_back(piece);
          piece = StrokePath{};
        }
      }
      if (drawing) {
        piece.points.push_back(stroke.points[i]);
        piece.widths.push_back(stroke.widths[i]);
      }
    }
    if (drawing && piece.points.size() >= 2) out.push_back(piece);
  }
  return out;
}

std::vector<InkPolygon> stipples(const std::vector<InkSample>& samples, const StippleStyle& style, Rng& rng) {
  std::vector<InkPolygon> dots;
  const float area = 0.25f * std::numbers::pi_v<float> * style.diameter * style.diameter;
  float next = rng.uniform(0.0f, 2.0f);  // arc length to the next dot
  for (size_t i = 1; i < samples.size(); ++i) {
    const glm::vec2 a = samples[i - 1].pixel, b = samples[i].pixel;
    const float length = glm::length(b - a);
    if (!(length > 0.0f)) continue;
    const glm::vec2 side = glm::vec2(a.y - b.y, b.x - a.x) / length;
    float at = 0.0f;
    while (at + next <= length) {
      at += next;
      const float t = at / length;
      const float thickness = glm::mix(samples[i - 1].thickness, samples[i].thickness, t);
      if (thickness <= 1e-3f) {
        next = 1.0f;
        continue;
      }
      next = area / thickness * rng.uniform(1.0f - style.spacing_jitter, 1.0f + style.spacing_jitter);
      const glm::vec2 centre = glm::mix(a, b, t) + side * (style.offset * rng.uniform(-1.0f, 1.0f));
      const float radius = 0.5f * style.diameter * rng.uniform(0.85f, 1.15f);
      InkPolygon dot;
      for (int k = 0; k < 10; ++k) {
        const float angle = kTwoPi * float(k) / 10.0f;
        dot.points.push_back(centre + radius * glm::vec2(std::cos(angle), std::sin(angle)));
      }
      dots.push_back(std::move(dot));
    }
    next -= length - at;
  }
  return dots;
}

}  // namespace relievo
