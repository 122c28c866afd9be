#include "relief/mesh_checks.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "mesh/manifold.h"
#include "relief/spine_jags.h"

namespace relievo {

namespace {

bool finite(glm::vec3 v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

}  // namespace

MeshCheck check_stroke_mesh(const StrokeMesh& mesh, const Polygon* outline, const MeshCheckParams& params) {
  MeshCheck c;
  const auto fail = [&](const std::string& why) {
    if (c.failure.empty()) c.failure = why;
  };
  const size_t nv = mesh.positions.size(), nf = mesh.triangles.size();
  c.sizes = nv > 0 && nf > 0 && mesh.normals.size() == nv && mesh.colors.size() == nv &&
            mesh.boundary.size() == nv && mesh.spine.size() == nv;
  for (const glm::uvec3& t : mesh.triangles)
    if (t.x >= nv || t.y >= nv || t.z >= nv || t.x == t.y || t.y == t.z || t.z == t.x) c.sizes = false;
  for (size_t v = 0; c.sizes && v < nv; ++v)
    if (!finite(mesh.positions[v]) || !finite(mesh.normals[v]) || !finite(mesh.colors[v])) c.sizes = false;
  if (!c.sizes) {
    fail("array sizes, indices or non-finite values");
    return c;
  }

  // Edges and manifoldness.
  const EdgeTopology topology = edge_topology(nv, mesh.triangles);
  const std::vector<int64_t>& boundary_next = topology.boundary_next;
  std::vector<uint8_t> on_boundary_edge(nv, 0);
  for (size_t v = 0; v < nv; ++v)
    if (boundary_next[v] >= 0) on_boundary_edge[v] = on_boundary_edge[size_t(boundary_next[v])] = 1;
  c.manifold = topology.manifold;
  c.euler = int(nv) - int(topology.edges.size()) + int(nf);
  if (!c.manifold)
    fail("not a 2-manifold (edge with > 2 faces, inconsistent orientation, pinched or unused vertex)");

  // Boundary loops.
  std::vector<uint8_t> seen(nv, 0);
  for (size_t v = 0; v < nv; ++v) {
    if (boundary_next[v] < 0 || seen[v]) continue;
    size_t u = v, steps = 0;
    while (!seen[u] && boundary_next[u] >= 0 && steps++ <= nv) seen[u] = 1, u = size_t(boundary_next[u]);
    if (u == v)
      ++c.boundary_loops;
    else
      c.manifold = false;
  }
  // Without the outline, any number of loops is fine as long as the mesh is one disc with holes.
  const size_t loops = outline ? outline->loop_count() : std::max<size_t>(1, c.boundary_loops);
  if (c.euler != 1 - int(loops - 1))
    fail("Euler characteristic " + std::to_string(c.euler) + ", expected " + std::to_string(2 - int(loops)));
  if (c.boundary_loops != loops)
    fail(std::to_string(c.boundary_loops) + " boundary loops, expected " + std::to_string(loops));
  c.boundary_flags = true;
  for (size_t v = 0; v < nv; ++v)
    if (bool(on_boundary_edge[v]) != bool(mesh.boundary[v])) c.boundary_flags = false;
  if (!c.boundary_flags) fail("boundary flags differ from the boundary edges");

  // Orientation, canvas, heights, areas.
  size_t upward = 0;
  c.min_area = std::numeric_limits<float>::max();
  for (const glm::uvec3& t : mesh.triangles) {
    const glm::vec3 a = mesh.positions[t.x], b = mesh.positions[t.y], d = mesh.positions[t.z];
    if (glm::cross(b - a, d - a).z > 0.0f) ++upward;
    c.min_area = std::min(c.min_area, 0.5f * ((b.x - a.x) * (d.y - a.y) - (b.y - a.y) * (d.x - a.x)));
  }
  c.upward = float(upward) / float(nf);
  if (c.upward < params.min_upward) fail("only " + std::to_string(c.upward) + " of the faces face up");
  c.boundary_on_canvas = true;
  c.heights_nonnegative = true;
  float height_max = 0.0f;
  std::vector<glm::vec2> boundary_points;
  float shortest_boundary_edge = std::numeric_limits<float>::max();
  for (size_t v = 0; v < nv; ++v) {
    const float z = mesh.positions[v].z;
    height_max = std::max(height_max, z);
    if (z < 0.0f) c.heights_nonnegative = false;
    if (mesh.boundary[v]) {
      if (z != 0.0f) c.boundary_on_canvas = false;
      boundary_points.push_back(glm::vec2(mesh.positions[v]));
      if (boundary_next[v] >= 0)
        shortest_boundary_edge = std::min(
            shortest_boundary_edge,
            glm::distance(glm::vec2(mesh.positions[v]), glm::vec2(mesh.positions[size_t(boundary_next[v])])));
    }
  }
  if (!c.boundary_on_canvas) fail("a boundary vertex is off the canvas (z != 0)");
  if (!c.heights_nonnegative) fail("a negative height");
  c.boundary_on_outline = true;
  if (outline) {
    std::vector<glm::vec2> expected = outline->points;
    const auto less = [](glm::vec2 a, glm::vec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); };
    std::sort(expected.begin(), expected.end(), less);
    std::sort(boundary_points.begin(), boundary_points.end(), less);
    c.boundary_on_outline = expected == boundary_points;
    if (!c.boundary_on_outline) fail("the boundary vertices are not the outline's points");
  }
  // ε scales with the finest outline detail, the shortest outline edge (the outline stage resamples
  // evenly, so for its polygons that is close to the mean edge).
  float edge = shortest_boundary_edge;
  if (outline) {
    edge = std::numeric_limits<float>::max();
    for (uint32_t v = 0; v < outline->points.size(); ++v)
      edge = std::min(edge, glm::distance(outline->points[v], outline->points[outline->next(v)]));
  }
  if (edge == std::numeric_limits<float>::max()) edge = 0.0f;
  c.area_epsilon = params.min_area_fraction * edge * edge;
  if (!(c.min_area >= c.area_epsilon))
    fail("a triangle of area " + std::to_string(c.min_area) + " below ε = " + std::to_string(c.area_epsilon));

  // Spine dips, over the edges joining two spine vertices.
  std::vector<glm::uvec2> spine_edges;
  for (const glm::uvec2& e : topology.edges)
    if (mesh.spine[e.x] && mesh.spine[e.y]) spine_edges.push_back(e);
  std::vector<float> z(nv);
  for (size_t v = 0; v < nv; ++v)
    z[v] = mesh.spine[v] ? mesh.positions[v].z : std::numeric_limits<float>::max();
  c.spine_dips = count_spine_dips(spine_edges, z, params.spine_dip_tolerance * height_max);
  if (c.spine_dips)
    fail(std::to_string(c.spine_dips) + " spine vertices lower than all their spine neighbours");
  return c;
}

}  // namespace relievo
