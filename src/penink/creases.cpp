#include "penink/creases.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "core/parallel.h"
#include "mesh/vertex_adjacency.h"

namespace relievo {

namespace {

struct CreaseEdge {
  uint32_t a, b;  // welded vertex groups, a < b
  uint32_t object;
};

// Every crease edge once, sorted by its groups.
std::vector<CreaseEdge> crease_edges(const Mesh& mesh, const VertexAdjacency& adjacency,
                                     float crease_degrees) {
  const size_t faces = mesh.triangles.size();
  std::vector<glm::vec3> normal(faces);
  for (size_t f = 0; f < faces; ++f) {
    const glm::uvec3 t = mesh.triangles[f];
    const glm::vec3 n =
        glm::cross(mesh.positions[t.y] - mesh.positions[t.x], mesh.positions[t.z] - mesh.positions[t.x]);
    const float length = glm::length(n);
    normal[f] = length > 0.0f && std::isfinite(length) ? n / length : glm::vec3(0.0f);
  }
  struct Side {
    uint64_t key;
    uint32_t face;
  };
  std::vector<Side> sides;
  sides.reserve(3 * faces);
  for (size_t f = 0; f < faces; ++f) {
    if (normal[f] == glm::vec3(0.0f)) continue;
    const glm::uvec3 t = mesh.triangles[f];
    const std::array<uint32_t, 3> g = {adjacency.group[t.x], adjacency.group[t.y], adjacency.group[t.z]};
    for (int k = 0; k < 3; ++k) {
      const uint32_t a = g[size_t(k)], b = g[size_t((k + 1) % 3)];
      if (a == b) continue;
      sides.push_back({uint64_t(std::min(a, b)) << 32 | std::max(a, b), uint32_t(f)});
    }
  }
  std::sort(sides.begin(), sides.end(),
            [](const Side& x, const Side& y) { return x.key != y.key ? x.key < y.key : x.face < y.face; });
  const float cosine = std::cos(crease_degrees * std::numbers::pi_v<float> / 180.0f);
  std::vector<CreaseEdge> creases;
  for (size_t i = 0; i < sides.size();) {
    size_t j = i + 1;
    while (j < sides.size() && sides[j].key == sides[i].key) ++j;
    const bool crease =
        j - i > 2 || (j - i == 2 && glm::dot(normal[sides[i].face], normal[sides[i + 1].face]) < cosine);
    if (crease)
      creases.push_back(
          {uint32_t(sides[i].key >> 32), uint32_t(sides[i].key), mesh.object_of(sides[i].face)});
    i = j;
  }
  return creases;
}

}  // namespace

std::vector<CreaseLine> crease_lines(const Mesh& mesh, float crease_degrees) {
  if (mesh.triangles.empty()) return {};
  const VertexAdjacency adjacency = vertex_adjacency(mesh.positions, mesh.triangles);
  const std::vector<CreaseEdge> edges = crease_edges(mesh, adjacency, crease_degrees);
  // Incident crease edges per group, in compressed rows.
  const size_t groups = adjacency.group_count();
  std::vector<uint32_t> start(groups + 1, 0), incident(2 * edges.size());
  for (const CreaseEdge& e : edges) ++start[e.a + 1], ++start[e.b + 1];
  for (size_t g = 0; g < groups; ++g) start[g + 1] += start[g];
  std::vector<uint32_t> fill(start.begin(), start.end() - 1);
  for (uint32_t i = 0; i < edges.size(); ++i)
    incident[fill[edges[i].a]++] = i, incident[fill[edges[i].b]++] = i;
  std::vector<char> used(edges.size(), 0);
  const auto degree = [&](uint32_t g) { return start[g + 1] - start[g]; };
  const auto walk = [&](uint32_t g, uint32_t edge) {
    CreaseLine line;
    line.object = edges[edge].object;
    line.points.push_back(mesh.positions[adjacency.representative[g]]);
    for (;;) {
      used[edge] = 1;
      g = edges[edge].a == g ? edges[edge].b : edges[edge].a;
      line.points.push_back(mesh.positions[adjacency.representative[g]]);
      if (degree(g) != 2) break;
      const uint32_t other = incident[start[g]] == edge ? incident[start[g] + 1] : incident[start[g]];
      if (used[other] || edges[other].object != line.object) break;
      edge = other;
    }
    return line;
  };
  std::vector<CreaseLine> lines;
  for (uint32_t g = 0; g < groups; ++g) {
    if (degree(g) == 2) continue;
    for (uint32_t k = start[g]; k < start[g + 1]; ++k)
      if (!used[incident[k]]) lines.push_back(walk(g, incident[k]));
  }
  for (uint32_t i = 0; i < edges.size(); ++i)
    if (!used[i]) lines.push_back(walk(edges[i].a, i));  // loops, and runs cut by an object change
  return lines;
}

namespace {

bool visible_at(const Canvas& canvas, glm::vec2 pixel, float depth, uint32_t object, float tolerance,
                const Image<uint8_t>* blocked) {
  const int x = int(std::floor(pixel.x)), y = int(std::floor(pixel.y));
  if (!canvas.object_id.contains(x, y) || (blocked && (*blocked)(x, y))) return false;
  float nearest = INFINITY, farthest = -INFINITY;
  for (int v = y - 1; v <= y + 1; ++v)
    for (int u = x - 1; u <= x + 1; ++u) {
      if (!canvas.object_id.contains(u, v) || canvas.object_id(u, v) != int32_t(object)) continue;
      nearest = std::min(nearest, canvas.depth(u, v));
      farthest = std::max(farthest, canvas.depth(u, v));
    }
  return nearest <= depth * (1.0f + tolerance) && farthest >= depth * (1.0f - tolerance);
}

std::vector<CreaseTrace> trace_line(const CreaseLine& line, const Canvas& canvas,
                                    const glm::mat4& view_projection, float tolerance, float spacing,
                                    const Image<uint8_t>* blocked) {
  const float w = float(canvas.width), h = float(canvas.height);
  // Pixel position and view depth (clip w) of a model point; depth <= 0 behind the camera.
  const auto project = [&](glm::vec3 p) {
    const glm::vec4 c = view_projection * glm::vec4(p, 1.0f);
    if (!(c.w > 0.0f)) return glm::vec3(0.0f, 0.0f, -1.0f);
    return glm::vec3((c.x / c.w * 0.5f + 0.5f) * w, (0.5f - c.y / c.w * 0.5f) * h, c.w);
  };
  std::vector<CreaseTrace> traces;
  CreaseTrace current;
  const auto close = [&] {
    if (current.points.size() >= 2) traces.push_back(std::move(current));
    current = CreaseTrace{};
  };
  for (size_t i = 0; i + 1 < line.points.size(); ++i) {
    const glm::vec3 a = project(line.points[i]), b = project(line.points[i + 1]);
    float extent = a.z > 0.0f && b.z > 0.0f ? glm::length(glm::vec2(b) - glm::vec2(a)) : 0.0f;
    if (!std::isfinite(extent)) extent = 0.0f;
    const int steps = int(std::clamp(std::ceil(extent / spacing), 1.0f, 16384.0f));
    for (int k = i == 0 ? 0 : 1; k <= steps; ++k) {
      const glm::vec3 q = project(glm::mix(line.points[i], line.points[i + 1], float(k) / float(steps)));
      if (q.z > 0.0f && visible_at(canvas, glm::vec2(q), q.z, line.object, tolerance, blocked))
        current.points.push_back(glm::vec2(q));
      else
        close();
    }
  }
  close();
  return traces;
}

}  // namespace

std::vector<CreaseTrace> visible_creases(const std::vector<CreaseLine>& lines, const Canvas& canvas,
                                         const Camera& camera, float tolerance, float spacing,
                                         const Image<uint8_t>* blocked) {
  const glm::mat4 view_projection = camera.view_projection();
  std::vector<std::vector<CreaseTrace>> per_line(lines.size());
  parallel_for(lines.size(), 0, [&](size_t i) {
    per_line[i] = trace_line(lines[i], canvas, view_projection, tolerance, spacing, blocked);
  });
  std::vector<CreaseTrace> traces;
  for (auto& list : per_line)
    for (CreaseTrace& t : list) traces.push_back(std::move(t));
  return traces;
}

}  // namespace relievo
