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

// Records the first failed property.
void fail(MeshCheck& c, const std::string& why) {
  if (c.failure.empty()) c.failure = why;
}

// Array sizes, indices in range and distinct within each triangle, finite values.
void check_sizes(const StrokeMesh& mesh, MeshCheck& c) {
  const size_t nv = mesh.positions.size(), nf = mesh.triangles.size();
  c.sizes = nv > 0 && nf > 0 && mesh.normals.size() == nv && mesh.colors.size() == nv &&
            mesh.boundary.size() == nv && mesh.spine.size() == nv;
  for (const glm::uvec3& t : mesh.triangles)
    if (t.x >= nv || t.y >= nv || t.z >= nv || t.x == t.y || t.y == t.z || t.z == t.x) c.sizes = false;
  for (size_t v = 0; c.sizes && v < nv; ++v)
    if (!finite(mesh.positions[v]) || !finite(mesh.normals[v]) || !finite(mesh.colors[v])) c.sizes = false;
  if (!c.sizes) fail(c, "array sizes, indices or non-finite values");
}

// Manifoldness, boundary loops, Euler characteristic and boundary flags.
void check_topology(const StrokeMesh& mesh, const Polygon* outline, const EdgeTopology& topology,
                    MeshCheck& c) {
  const size_t nv = mesh.positions.size();
  const std::vector<int64_t>& boundary_next = topology.boundary_next;
  c.manifold = topology.manifold;
  c.euler = int(nv) - int(topology.edges.size()) + int(mesh.triangles.size());
  if (!c.manifold)
    fail(c, "not a 2-manifold (edge with > 2 faces, inconsistent orientation, pinched or unused vertex)");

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
    fail(c,
         "Euler characteristic " + std::to_string(c.euler) + ", expected " + std::to_string(2 - int(loops)));
  if (c.boundary_loops != loops)
    fail(c, std::to_string(c.boundary_loops) + " boundary loops, expected " + std::to_string(loops));

  std::vector<uint8_t> on_boundary_edge(nv, 0);
  for (size_t v = 0; v < nv; ++v)
    if (boundary_next[v] >= 0) on_boundary_edge[v] = on_boundary_edge[size_t(boundary_next[v])] = 1;
  c.boundary_flags = true;
  for (size_t v = 0; v < nv; ++v)
    if (bool(on_boundary_edge[v]) != bool(mesh.boundary[v])) c.boundary_flags = false;
  if (!c.boundary_flags) fail(c, "boundary flags differ from the boundary edges");
}

// Orientation (share of upward faces) and the smallest planar triangle area.
void check_faces(const StrokeMesh& mesh, const MeshCheckParams& params, MeshCheck& c) {
  size_t upward = 0;
  c.min_area = std::numeric_limits<float>::max();
  for (const glm::uvec3& t : mesh.triangles) {
    const glm::vec3 a = mesh.positions[t.x], b = mesh.positions[t.y], d = mesh.positions[t.z];
    if (glm::cross(b - a, d - a).z > 0.0f) ++upward;
    c.min_area = std::min(c.min_area, 0.5f * ((b.x - a.x) * (d.y - a.y) - (b.y - a.y) * (d.x - a.x)));
  }
  c.upward = float(upward) / float(mesh.triangles.size());
  if (c.upward < params.min_upward) fail(c, "only " + std::to_string(c.upward) + " of the faces face up");
}

struct VertexExtents {
  float height_max = 0.0f;
  float shortest_boundary_edge = std::numeric_limits<float>::max();
};

// Boundary on the canvas and on the outline's points, heights non-negative.
VertexExtents check_vertices(const StrokeMesh& mesh, const Polygon* outline,
                             const std::vector<int64_t>& boundary_next, MeshCheck& c) {
  VertexExtents extents;
  c.boundary_on_canvas = true;
  c.heights_nonnegative = true;
  std::vector<glm::vec2> boundary_points;
  for (size_t v = 0; v < mesh.positions.size(); ++v) {
    const float z = mesh.positions[v].z;
    extents.height_max = std::max(extents.height_max, z);
    if (z < 0.0f) c.heights_nonnegative = false;
    if (mesh.boundary[v]) {
      if (z != 0.0f) c.boundary_on_canvas = false;
      boundary_points.push_back(glm::vec2(mesh.positions[v]));
      if (boundary_next[v] >= 0)
        extents.shortest_boundary_edge = std::min(
            extents.shortest_boundary_edge,
            glm::distance(glm::vec2(mesh.positions[v]), glm::vec2(mesh.positions[size_t(boundary_next[v])])));
    }
  }
  if (!c.boundary_on_canvas) fail(c, "a boundary vertex is off the canvas (z != 0)");
  if (!c.heights_nonnegative) fail(c, "a negative height");
  c.boundary_on_outline = true;
  if (outline) {
    std::vector<glm::vec2> expected = outline->points;
    const auto less = [](glm::vec2 a, glm::vec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); };
    std::sort(expected.begin(), expected.end(), less);
    std::sort(boundary_points.begin(), boundary_points.end(), less);
    c.boundary_on_outline = expected == boundary_points;
    if (!c.boundary_on_outline) fail(c, "the boundary vertices are not the outline's points");
  }
  return extents;
}

// The smallest triangle against ε, which scales with the finest outline detail, the shortest outline edge
// (the outline stage resamples evenly, so for its polygons that is close to the mean edge).
void check_min_area(const Polygon* outline, float shortest_boundary_edge, const MeshCheckParams& params,
                    MeshCheck& c) {
  float edge = shortest_boundary_edge;
  if (outline) {
    edge = std::numeric_limits<float>::max();
    for (uint32_t v = 0; v < outline->points.size(); ++v)
      edge = std::min(edge, glm::distance(outline->points[v], outline->points[outline->next(v)]));
  }
  if (edge == std::numeric_limits<float>::max()) edge = 0.0f;
  c.area_epsilon = params.min_area_fraction * edge * edge;
  if (!(c.min_area >= c.area_epsilon))
    fail(c,
         "a triangle of area " + std::to_string(c.min_area) + " below ε = " + std::to_string(c.area_epsilon));
}

// Spine dips, over the edges joining two spine vertices.
void check_spine_dips(const StrokeMesh& mesh, const EdgeTopology& topology, float height_max,
                      const MeshCheckParams& params, MeshCheck& c) {
  std::vector<glm::uvec2> spine_edges;
  for (const glm::uvec2& e : topology.edges)
    if (mesh.spine[e.x] && mesh.spine[e.y]) spine_edges.push_back(e);
  std::vector<float> z(mesh.positions.size());
  for (size_t v = 0; v < z.size(); ++v)
    z[v] = mesh.spine[v] ? mesh.positions[v].z : std::numeric_limits<float>::max();
  c.spine_dips = count_spine_dips(spine_edges, z, params.spine_dip_tolerance * height_max);
  if (c.spine_dips)
    fail(c, std::to_string(c.spine_dips) + " spine vertices lower than all their spine neighbours");
}

}  // namespace

MeshCheck check_stroke_mesh(const StrokeMesh& mesh, const Polygon* outline, const MeshCheckParams& params) {
  MeshCheck c;
  check_sizes(mesh, c);
  if (!c.sizes) return c;
  const EdgeTopology topology = edge_topology(mesh.positions.size(), mesh.triangles);
  check_topology(mesh, outline, topology, c);
  check_faces(mesh, params, c);
  const VertexExtents extents = check_vertices(mesh, outline, topology.boundary_next, c);
  check_min_area(outline, extents.shortest_boundary_edge, params, c);
  check_spine_dips(mesh, topology, extents.height_max, params, c);
  return c;
}

}  // namespace relievo
