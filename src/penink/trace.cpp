#include "penink/trace.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <unordered_map>

namespace relievo {

/// Where a line crosses a mesh edge; `face` is the triangle of the segment leaving it along the chain.
struct LineTracer::Crossing {
  glm::vec2 uv{0.0f};
  glm::vec3 position{0.0f};
  uint32_t face = 0;
};

namespace {

constexpr size_t kBuckets = 512;

// A crossing's identity: the edge's two vertices and the crossing's exact uv, so that pieces join only
// across an edge whose two faces agree on its uvs (not across a seam).
struct EdgeKey {
  uint32_t a, b, u, v;
  bool operator==(const EdgeKey&) const = default;
};

struct EdgeKeyHash {
  size_t operator()(const EdgeKey& k) const {
    uint64_t h = (uint64_t(k.a) * 0x9E3779B97F4A7C15ull) ^ (uint64_t(k.b) + 0x632BE59BD9B4E019ull);
    h ^= (uint64_t(k.u) << 32 | k.v) * 0xBF58476D1CE4E5B9ull;
    return size_t(h ^ (h >> 31));
  }
};

uint32_t bits(float x) {
  uint32_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

struct Segment {
  EdgeKey key[2];
  glm::vec2 uv[2];
  glm::vec3 position[2];
  uint32_t face;
};

}  // namespace

LineTracer::LineTracer(const Mesh& mesh, const SurfaceDomain& domain, const Canvas& canvas, const Camera& camera,
                       const Image<float>& tone, const std::vector<glm::vec2>& normals,
                       const TraceParams& params)
    : mesh_(mesh), domain_(domain), canvas_(canvas), tone_(tone), camera_(camera), view_(camera.view()),
      projection_(camera), normals_(normals), params_(params) {
  front_.resize(mesh.triangles.size());
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    const glm::uvec3 t = mesh.triangles[f];
    const glm::vec3 p0 = mesh.positions[t.x];
    const glm::vec3 n = glm::cross(mesh.positions[t.y] - p0, mesh.positions[t.z] - p0);
    front_[f] = glm::dot(n, camera.eye - p0) > 0.0f;
  }
  // The same-depth tolerance: relative slack plus the depth change to a neighbour of the same object.
  depth_slack_.reset(canvas.width, canvas.height, 0.0f);
  for (int y = 0; y < canvas.height; ++y)
    for (int x = 0; x < canvas.width; ++x) {
      if (!canvas.covered(x, y)) continue;
      const float d = canvas.depth(x, y);
      float change = 0.0f;
      const int nx[4] = {x - 1, x + 1, x, x}, ny[4] = {y, y, y - 1, y + 1};
      for (int k = 0; k < 4; ++k)
        if (nx[k] >= 0 && ny[k] >= 0 && nx[k] < canvas.width && ny[k] < canvas.height &&
            canvas.object_id(nx[k], ny[k]) == canvas.object_id(x, y))
          change = std::max(change, std::abs(canvas.depth(nx[k], ny[k]) - d));
      depth_slack_(x, y) = params.depth_tolerance * d + change;
    }
  // Faces bucketed by their range of s = n·uv, per chart.
  const uint32_t charts = domain.chart_count;
  std::vector<float> lo(charts, std::numeric_limits<float>::infinity()), hi(charts, -lo[0]);
  std::vector<glm::vec2> range(mesh.triangles.size());
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    const auto& uv = domain.corner_uv[f];
    const glm::vec2 normal = normals[domain.face_chart[f]];
    const float s0 = glm::dot(normal, uv[0]), s1 = glm::dot(normal, uv[1]), s2 = glm::dot(normal, uv[2]);
    range[f] = {std::min({s0, s1, s2}), std::max({s0, s1, s2})};
    const uint32_t c = domain.face_chart[f];
    lo[c] = std::min(lo[c], range[f].x);
    hi[c] = std::max(hi[c], range[f].y);
  }
  bucket_lo_ = lo;
  bucket_width_.assign(charts, 1.0f);
  buckets_.assign(charts, std::vector<std::vector<uint32_t>>(kBuckets));
  for (uint32_t c = 0; c < charts; ++c)
    if (hi[c] > lo[c]) bucket_width_[c] = (hi[c] - lo[c]) / float(kBuckets) * (1.0f + 1e-6f);
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    const uint32_t c = domain.face_chart[f];
    if (!(range[f].y > range[f].x)) continue;
    const size_t first = size_t(std::max(0.0f, (range[f].x - lo[c]) / bucket_width_[c]));
    const size_t last = std::min(kBuckets - 1, size_t(std::max(0.0f, (range[f].y - lo[c]) / bucket_width_[c])));
    for (size_t k = first; k <= last; ++k) buckets_[c][k].push_back(uint32_t(f));
  }
}

std::vector<std::vector<LineTracer::Crossing>> LineTracer::chains(uint32_t chart, float offset) const {
  std::vector<std::vector<Crossing>> result;
  const float k = std::floor((offset - bucket_lo_[chart]) / bucket_width_[chart]);
  if (!(k >= 0.0f) || k >= float(kBuckets)) return result;
  std::vector<Segment> segments;
  for (uint32_t f : buckets_[chart][size_t(k)]) {
    const glm::uvec3 t = mesh_.triangles[f];
    const uint32_t vertex[3] = {t.x, t.y, t.z};
    const auto& uv = domain_.corner_uv[f];
    Segment segment{};
    int found = 0;
    for (int e = 0; e < 3 && found < 2; ++e) {
      int i = e, j = (e + 1) % 3;
      if (vertex[j] < vertex[i]) std::swap(i, j);  // canonical order: both faces compute the same bits
      const float si = glm::dot(normals_[chart], uv[i]), sj = glm::dot(normals_[chart], uv[j]);
      if ((si > offset) == (sj > offset)) continue;
      const float a = (offset - si) / (sj - si);
      segment.uv[found] = uv[i] + a * (uv[j] - uv[i]);
      segment.position[found] = mesh_.positions[vertex[i]] + a * (mesh_.positions[vertex[j]] - mesh_.positions[vertex[i]]);
      segment.key[found] = {vertex[i], vertex[j], bits(segment.uv[found].x), bits(segment.uv[found].y)};
      ++found;
    }
    if (found < 2) continue;
    segment.face = f;
    segments.push_back(segment);
  }
  std::unordered_map<EdgeKey, std::vector<uint32_t>, EdgeKeyHash> at;
  for (uint32_t i = 0; i < segments.size(); ++i)
    for (int e = 0; e < 2; ++e) at[segments[i].key[e]].push_back(i);
  std::vector<uint8_t> used(segments.size(), 0);
  const auto walk = [&](uint32_t first, int end) {
    std::vector<Crossing>& chain = result.emplace_back();
    uint32_t s = first;
    while (true) {
      used[s] = 1;
      chain.push_back({segments[s].uv[end], segments[s].position[end], segments[s].face});
      const int other = 1 - end;
      chain.push_back({segments[s].uv[other], segments[s].position[other], segments[s].face});
      const EdgeKey& key = segments[s].key[other];
      uint32_t next = UINT32_MAX;
      for (uint32_t candidate : at[key])
        if (!used[candidate]) next = candidate;
      if (next == UINT32_MAX) break;
      end = segments[next].key[0] == key ? 0 : 1;
      chain.pop_back();  // the shared crossing starts the next segment
      s = next;
    }
  };
  for (uint32_t i = 0; i < segments.size(); ++i)
    for (int e = 0; e < 2; ++e)
      if (!used[i] && at[segments[i].key[e]].size() == 1) walk(i, e);
  for (uint32_t i = 0; i < segments.size(); ++i)
    if (!used[i]) walk(i, 0);  // closed loops
  return result;
}

PathVertex LineTracer::vertex_at(uint32_t face, glm::vec2 uv, glm::vec3 position) const {
  PathVertex v;
  v.pixel = projection_.pixel(position);
  v.uv = uv;
  v.position = position;
  v.depth = -(view_ * glm::vec4(position, 1.0f)).z;
  v.face = face;
  // Float clamps first: a pixel far off the canvas must not overflow the integer conversion.
  const bool finite = std::isfinite(v.pixel.x) && std::isfinite(v.pixel.y);
  const float x = finite ? std::clamp(v.pixel.x, 0.0f, float(tone_.width - 1)) : 0.0f;
  const float y = finite ? std::clamp(v.pixel.y, 0.0f, float(tone_.height - 1)) : 0.0f;
  v.tone = tone_(int(x), int(y));
  return v;
}

bool LineTracer::visible(const PathVertex& v) const {
  const float fx = std::floor(v.pixel.x), fy = std::floor(v.pixel.y);
  if (!(fx >= 0.0f && fy >= 0.0f && fx < float(canvas_.width) && fy < float(canvas_.height))) return false;
  const int x = int(fx), y = int(fy);
  if (canvas_.object_id(x, y) != int32_t(mesh_.object_of(v.face))) return false;  // same object
  const int32_t shown = canvas_.face(x, y);
  if (shown < 0 || front_[size_t(shown)] != front_[v.face]) return false;  // same orientation
  return std::abs(canvas_.depth(x, y) - v.depth) <= depth_slack_(x, y);  // same depth
}

void LineTracer::add_segment(const PathVertex& a, const PathVertex& b, int depth,
                             std::vector<PathVertex>* out) const {
  const float length = glm::length(b.pixel - a.pixel);
  bool split = length > params_.max_step;
  PathVertex mid;
  if (depth < 12 && length > params_.min_step) {
    mid = vertex_at(b.face, 0.5f * (a.uv + b.uv), 0.5f * (a.position + b.position));
    split = split || std::abs(mid.tone - 0.5f * (a.tone + b.tone)) > params_.tone_change;
  } else {
    split = false;
  }
  if (!split) {
    out->push_back(b);
    return;
  }
  add_segment(a, mid, depth + 1, out);
  add_segment(mid, b, depth + 1, out);
}

std::vector<SurfacePath> LineTracer::trace(uint32_t chart, float offset) const {
  std::vector<SurfacePath> paths;
  for (const std::vector<Crossing>& chain : chains(chart, offset)) {
    // Dense vertices of the front-facing stretches; a back-facing segment (beyond the silhouette) ends one.
    std::vector<std::vector<PathVertex>> stretches(1);
    for (size_t k = 0; k + 1 < chain.size(); ++k) {
      const uint32_t f = chain[k].face;
      if (!front_[f]) {
        if (!stretches.back().empty()) stretches.emplace_back();
        continue;
      }
      std::vector<PathVertex>& dense = stretches.back();
      const PathVertex a = vertex_at(f, chain[k].uv, chain[k].position);
      if (dense.empty()) dense.push_back(a);
      add_segment(a, vertex_at(f, chain[k + 1].uv, chain[k + 1].position), 0, &dense);
    }
    for (const std::vector<PathVertex>& dense : stretches) {
      SurfacePath run;
      const auto close = [&] {
        if (run.vertices.size() >= 2) paths.push_back(std::move(run));
        run = SurfacePath{};
      };
      bool was_visible = false;
      for (size_t i = 0; i < dense.size(); ++i) {
        const bool now = visible(dense[i]);
        if (i > 0 && now != was_visible) {
          // Bisect between the last vertex and this one for the change of visibility.
          PathVertex in = now ? dense[i] : dense[i - 1], out = now ? dense[i - 1] : dense[i];
          for (int step = 0; step < 8; ++step) {
            const PathVertex mid = vertex_at(dense[i].face, 0.5f * (in.uv + out.uv), 0.5f * (in.position + out.position));
            (visible(mid) ? in : out) = mid;
          }
          run.vertices.push_back(in);
          if (!now) close();
        }
        if (now) run.vertices.push_back(dense[i]);
        was_visible = now;
      }
      close();
    }
  }
  return paths;
}

}  // namespace relievo
