#include "lineart/fishbone.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "lineart/direction_field.h"
#include "lineart/filler_ribs.h"

namespace relievo {

namespace {

constexpr float kPi = std::numbers::pi_v<float>;
const float kMaxTurnCosine = std::cos(kPi / 3.0f);  // a step turning more than 60° ends a streamline

float angle_of(glm::vec2 v) {
  return std::atan2(v.y, v.x);
}

// Signed angle from a to b in (−π, π].
float turn(glm::vec2 a, glm::vec2 b) {
  return std::atan2(a.x * b.y - a.y * b.x, glm::dot(a, b));
}

// One side of a streamline: Euler steps from `start`, first along `direction`.
std::vector<glm::vec2> trace_side(const Image<glm::vec2>& field, const TraceDomain& domain, glm::vec2 start,
                                  glm::vec2 direction, float step, int max_steps, float max_turn_degrees,
                                  bool stop_at_start) {
  std::vector<glm::vec2> points;
  glm::vec2 p = start, d = direction;
  const glm::vec2 first = direction;
  const float turn_cosine = max_turn_degrees >= 180.0f ? -2.0f : std::cos(max_turn_degrees * kPi / 180.0f);
  for (int i = 0; i < max_steps; ++i) {
    const glm::vec2 next = direction_at(field, p, d);
    if (next == glm::vec2(0.0f) || glm::dot(next, d) < kMaxTurnCosine || glm::dot(next, first) < turn_cosine)
      break;
    const glm::vec2 q = p + next * step;
    if (!domain.inside(q)) break;
    if (stop_at_start && i > 4 && glm::length(q - start) < step) break;
    points.push_back(q);
    p = q;
    d = next;
  }
  return points;
}

}  // namespace

const glm::vec2* Rib::vertex(int k) const {
  if (k == 0) return &origin;
  if (k > 0) return size_t(k) <= forward.size() ? &forward[size_t(k - 1)] : nullptr;
  return size_t(-k) <= backward.size() ? &backward[size_t(-k - 1)] : nullptr;
}

std::vector<glm::vec2> Rib::polyline() const {
  std::vector<glm::vec2> line(backward.rbegin(), backward.rend());
  line.push_back(origin);
  line.insert(line.end(), forward.begin(), forward.end());
  return line;
}

bool TraceDomain::inside(glm::vec2 p) const {
  const int x = int(std::floor(p.x)), y = int(std::floor(p.y));
  return labels->contains(x, y) && (*labels)(x, y) == label &&
         (!coherence || (*coherence)(x, y) >= min_coherence);
}

std::vector<glm::vec2> trace_streamline(const Image<glm::vec2>& field, const TraceDomain& domain,
                                        glm::vec2 start, float step, int max_steps, float max_turn_degrees) {
  const glm::vec2 d = direction_at(field, start, glm::vec2(0.0f));
  if (d == glm::vec2(0.0f) || !domain.inside(start)) return {start};
  const std::vector<glm::vec2> ahead =
      trace_side(field, domain, start, d, step, max_steps, max_turn_degrees, true);
  const std::vector<glm::vec2> behind =
      trace_side(field, domain, start, -d, step, max_steps, max_turn_degrees, true);
  std::vector<glm::vec2> line(behind.rbegin(), behind.rend());
  line.push_back(start);
  line.insert(line.end(), ahead.begin(), ahead.end());
  return line;
}

std::vector<glm::vec2> resample_polyline(const std::vector<glm::vec2>& line, float spacing) {
  if (line.empty()) return {};
  std::vector<glm::vec2> out{line.front()};
  float carried = 0.0f;  // arc length since the last sample
  for (size_t i = 1; i < line.size(); ++i) {
    const glm::vec2 a = line[i - 1], b = line[i];
    const float length = glm::length(b - a);
    float s = spacing - carried;
    for (; s <= length; s += spacing) out.push_back(a + (b - a) * (s / length));
    carried = length - (s - spacing);
  }
  return out;
}

Rib trace_rib(const Image<glm::vec2>& field, const TraceDomain& domain, glm::vec2 p0, glm::vec2 positive,
              float h, int max_steps, float max_turn_degrees) {
  Rib rib;
  rib.origin = p0;
  rib.key = true;
  glm::vec2 d = direction_at(field, p0, positive);
  if (d == glm::vec2(0.0f)) return rib;
  rib.forward = trace_side(field, domain, p0, d, h, max_steps, max_turn_degrees, false);
  rib.backward = trace_side(field, domain, p0, -d, h, max_steps, max_turn_degrees, false);
  return rib;
}

RibShape rib_shape(const Rib& rib) {
  RibShape shape;
  auto side = [&](const std::vector<glm::vec2>& points, glm::vec2 first, std::vector<float>& angles) {
    glm::vec2 previous = first;
    for (size_t i = 1; i < points.size(); ++i) {
      const glm::vec2 edge = points[i] - points[i - 1];
      angles.push_back(turn(previous, edge));
      previous = edge;
    }
  };
  if (!rib.forward.empty())
    shape.first_edge = rib.forward[0] - rib.origin;
  else if (!rib.backward.empty())
    shape.first_edge = rib.origin - rib.backward[0];
  if (!rib.forward.empty()) side(rib.forward, shape.first_edge, shape.forward);
  if (!rib.backward.empty()) side(rib.backward, -shape.first_edge, shape.backward);
  return shape;
}

RibShape blend_ribs(const RibShape& a, const RibShape& b, float t) {
  // A rib whose field vanished at its origin has no orientation: the other one gives it.
  if (a.first_edge == glm::vec2(0.0f)) return b;
  if (b.first_edge == glm::vec2(0.0f)) return a;
  RibShape g;
  const float length = 0.5f * (glm::length(a.first_edge) + glm::length(b.first_edge));
  const float angle = angle_of(a.first_edge) + t * turn(a.first_edge, b.first_edge);
  g.first_edge = length * glm::vec2(std::cos(angle), std::sin(angle));
  auto side = [t](const std::vector<float>& x, const std::vector<float>& y, std::vector<float>& out) {
    const size_t n = size_t(std::lround((1.0f - t) * float(x.size()) + t * float(y.size())));
    for (size_t i = 0; i < n; ++i) {
      const float xi = i < x.size() ? x[i] : 0.0f, yi = i < y.size() ? y[i] : 0.0f;
      out.push_back((1.0f - t) * xi + t * yi);
    }
  };
  side(a.forward, b.forward, g.forward);
  side(a.backward, b.backward, g.backward);
  return g;
}

Rib build_rib(const RibShape& shape, glm::vec2 p0, float h, const TraceDomain& domain, int extend) {
  Rib rib;
  rib.origin = p0;
  if (shape.first_edge == glm::vec2(0.0f)) return rib;
  auto side = [&](glm::vec2 first, const std::vector<float>& angles, std::vector<glm::vec2>& out) {
    glm::vec2 p = p0 + first;
    if (!domain.inside(p)) return;
    out.push_back(p);
    float theta = angle_of(first);
    const size_t n = angles.size() + size_t(std::max(extend, 0));
    for (size_t i = 0; i < n; ++i) {
      if (i < angles.size()) theta += angles[i];
      p += h * glm::vec2(std::cos(theta), std::sin(theta));
      if (!domain.inside(p)) return;
      out.push_back(p);
    }
  };
  side(shape.first_edge, shape.forward, rib.forward);
  side(-shape.first_edge, shape.backward, rib.backward);
  return rib;
}

std::vector<glm::vec2> trace_backbone(const Image<glm::vec2>& min_field, const TraceDomain& domain,
                                      glm::vec2 seed, const FishboneParams& params) {
  const std::vector<glm::vec2> line = trace_streamline(min_field, domain, seed, params.backbone_step,
                                                       params.max_steps, params.backbone_turn_degrees);
  return resample_polyline(line, params.spacing);
}

namespace {

// Key-rib sample indices: the samples nearest the given seeds, or every `every` samples; both ends.
std::vector<int> key_indices(const std::vector<glm::vec2>& backbone, const std::vector<glm::vec2>& key_seeds,
                             int every) {
  std::vector<int> keys{0, int(backbone.size()) - 1};
  if (key_seeds.empty()) {
    for (int i = std::max(every, 1); i + 1 < int(backbone.size()); i += std::max(every, 1)) keys.push_back(i);
  }
  for (glm::vec2 seed : key_seeds) {
    int best = 0;
    for (int i = 1; i < int(backbone.size()); ++i)
      if (glm::length(backbone[size_t(i)] - seed) < glm::length(backbone[size_t(best)] - seed)) best = i;
    keys.push_back(best);
  }
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  return keys;
}

// The backbone's left normal at sample i: the side every rib's positive half starts toward.
glm::vec2 left_normal(const std::vector<glm::vec2>& backbone, size_t i) {
  const glm::vec2 a = backbone[i > 0 ? i - 1 : 0], b = backbone[std::min(i + 1, backbone.size() - 1)];
  const glm::vec2 tangent = glm::normalize(b - a);
  return {-tangent.y, tangent.x};
}

}  // namespace

Fishbone build_fishbone(const Image<glm::vec2>& max_field, const Image<glm::vec2>& min_field,
                        const TraceDomain& domain, glm::vec2 seed, const std::vector<glm::vec2>& key_seeds,
                        const FishboneParams& params) {
  Fishbone fish;
  fish.backbone = trace_backbone(min_field, domain, seed, params);
  // A backbone of a few samples fans its ribs out from one point: no fishbone.
  if (fish.backbone.size() < size_t(std::max(params.min_backbone_samples, 2))) return Fishbone{};
  fish.key_samples = key_indices(fish.backbone, key_seeds, params.key_rib_every);
  const float h = params.edge_length;
  std::vector<RibShape> key_shapes;
  fish.ribs.resize(fish.backbone.size());
  for (int k : fish.key_samples) {
    Rib rib = trace_rib(max_field, domain, fish.backbone[size_t(k)], left_normal(fish.backbone, size_t(k)), h,
                        params.max_steps, params.rib_turn_degrees);
    key_shapes.push_back(rib_shape(rib));
    fish.ribs[size_t(k)] = std::move(rib);
  }
  // Blended ribs: t is the arc-length fraction between the two key samples (samples are equidistant).
  const int extend = int(std::ceil(4.0f * params.spacing / h)) + 2;
  for (size_t j = 0; j + 1 < fish.key_samples.size(); ++j) {
    const int a = fish.key_samples[j], b = fish.key_samples[j + 1];
    for (int l = a + 1; l < b; ++l) {
      const float t = float(l - a) / float(b - a);
      fish.ribs[size_t(l)] = build_rib(blend_ribs(key_shapes[j], key_shapes[j + 1], t),
                                       fish.backbone[size_t(l)], h, domain, extend);
    }
  }
  FillerParams filler;
  filler.spacing = params.spacing;
  filler.depth = params.filler_depth;
  fish.fillers = filler_ribs(fish.ribs, domain, filler);
  return fish;
}

}  // namespace relievo
