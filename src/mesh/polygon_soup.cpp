#include "mesh/polygon_soup.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "mesh/normals.h"
#include "mesh/soup_appearance.h"
#include "mesh/triangulate_polygon.h"

namespace relievo {

namespace {

bool finite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// A triangle is degenerate when two corners coincide or its height is below a millionth of its longest
// edge: such slivers have no meaningful normal in single precision and only disturb later stages.
bool degenerate(const std::vector<glm::vec3>& positions, uint32_t a, uint32_t b, uint32_t c) {
  if (a == b || b == c || a == c) return true;
  const glm::dvec3 pa(positions[a]), pb(positions[b]), pc(positions[c]);
  const double twice_area = glm::length(glm::cross(pb - pa, pc - pa));
  const double longest = std::max({glm::length(pb - pa), glm::length(pc - pb), glm::length(pa - pc)});
  return !(twice_area > 1e-6 * longest * longest);
}

void check_vertex_data(const PolygonSoup& soup, const std::string& file) {
  for (size_t i = 0; i < soup.positions.size(); ++i)
    if (!finite(soup.positions[i]))
      throw InputError(file,
                       "vertex " + std::to_string(i) + " has a non-finite coordinate (NaN or infinity)");
  for (size_t i = 0; i < soup.colors.size(); ++i) {
    const glm::vec4& c = soup.colors[i];
    if (!std::isfinite(c.r) || !std::isfinite(c.g) || !std::isfinite(c.b) || !std::isfinite(c.a))
      throw InputError(file, "vertex " + std::to_string(i) + " has a non-finite colour");
  }
}

// The face data agree with each other (a reader that got them out of step is a bug, but one that must not
// read past a vector), and the finished mesh stays under the ceilings: checked before any allocation.
void check_face_data(const PolygonSoup& soup, const std::string& file) {
  check_limit(soup.positions.size(), kMaxVertices, "vertices", file);
  uint64_t corners = 0, triangles = 0;
  for (size_t face = 0; face < soup.face_sizes.size(); ++face) {
    const uint32_t size = soup.face_sizes[face];
    if (size > kMaxPolygonCorners)
      throw InputError(file, "face " + std::to_string(face) + " has " + std::to_string(size) +
                                 " corners, more than the limit of " + std::to_string(kMaxPolygonCorners));
    corners += size;
    triangles += size > 2 ? size - 2 : 0;
  }
  check_limit(triangles, kMaxTriangles, "triangles", file);
  if (corners != soup.corners.size() ||
      (!soup.face_objects.empty() && soup.face_objects.size() != soup.face_sizes.size()))
    throw InputError(file, "inconsistent face data (corner or object counts do not match the faces)");
}

}  // namespace

void check_limit(uint64_t count, uint64_t limit, const std::string& what, const std::string& file) {
  if (count > limit)
    throw InputError(file,
                     what + ": " + std::to_string(count) + " exceeds the limit of " + std::to_string(limit));
}

LoadedMesh finish_polygon_soup(PolygonSoup soup, const std::string& file, const std::string& format) {
  check_face_data(soup, file);
  check_vertex_data(soup, file);
  const size_t vertex_count = soup.positions.size();

  LoadedMesh result;
  LoadReport& report = result.report;
  report.format = format;
  report.faces_dropped = soup.faces_dropped;
  report.warnings = soup.warnings;
  Mesh& mesh = result.mesh;
  const bool has_objects = !soup.face_objects.empty();
  SoupAppearance appearance(soup, file);

  // Triangulate every face (fans for convex polygons, ear clipping for concave ones), checking its
  // indices and dropping degenerate triangles.
  size_t start = 0;
  std::vector<uint32_t> polygon;
  std::vector<glm::uvec3> split;
  for (size_t face = 0; face < soup.face_sizes.size(); ++face) {
    const uint32_t size = soup.face_sizes[face];
    if (size < 3)
      throw InputError(file, "face " + std::to_string(face) + " has " + std::to_string(size) +
                                 " corners; a face needs at least three");
    polygon.clear();
    for (uint32_t k = 0; k < size; ++k) {
      const int64_t index = soup.corners[start + k];
      if (index < 0 || uint64_t(index) >= vertex_count)
        throw InputError(file, "face " + std::to_string(face) + " refers to vertex " + std::to_string(index) +
                                   " (counting from 0), but there are only " + std::to_string(vertex_count) +
                                   " vertices");
      polygon.push_back(uint32_t(index));
    }
    if (!appearance.empty()) appearance.begin_face(face, start, polygon);
    start += size;
    split.clear();
    const PolygonShape shape = triangulate_polygon(soup.positions, polygon, split);
    if (shape == PolygonShape::too_large)
      throw InputError(file, "face " + std::to_string(face) + " is a non-convex polygon of " +
                                 std::to_string(size) + " corners; such polygons are split only up to " +
                                 std::to_string(kMaxSplitCorners) + " corners");
    if (size > 3) ++report.polygons_triangulated;
    if (shape == PolygonShape::concave) ++report.polygons_concave;
    if (shape == PolygonShape::not_simple && size > 3) ++report.polygons_not_simple;
    for (const glm::uvec3& t : split) {
      if (degenerate(soup.positions, t.x, t.y, t.z)) {
        ++report.faces_dropped;
        continue;
      }
      mesh.triangles.push_back(t);
      if (has_objects) mesh.face_objects.push_back(soup.face_objects[face]);
      if (!appearance.empty()) appearance.keep(t);
    }
  }
  if (report.polygons_not_simple > 0)
    report.warnings.push_back(std::to_string(report.polygons_not_simple) +
                              " polygon(s) with crossing edges or no area were split as fans from their "
                              "first corner; their triangles may overlap");
  if (mesh.triangles.empty()) {
    if (report.faces_dropped > 0)
      throw InputError(file, "no usable faces: all " + std::to_string(report.faces_dropped) +
                                 " faces are degenerate (zero area)");
    throw InputError(file, "no faces");
  }

  // Keep only the vertices a kept triangle uses, in their original order.
  std::vector<uint32_t> new_index(vertex_count, UINT32_MAX);
  for (const glm::uvec3& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) new_index[t[k]] = 0;
  uint32_t kept = 0;
  for (uint32_t& index : new_index)
    if (index == 0) index = kept++;
  report.vertices_removed = vertex_count - kept;
  for (glm::uvec3& t : mesh.triangles) t = {new_index[t.x], new_index[t.y], new_index[t.z]};

  const bool normals_usable = soup.normals.size() == vertex_count &&
                              std::all_of(soup.normals.begin(), soup.normals.end(), [](const glm::vec3& n) {
                                return finite(n) && glm::length(n) > 1e-12f;
                              });
  const bool colors_present = soup.colors.size() == vertex_count;
  mesh.positions.reserve(kept);
  for (size_t i = 0; i < vertex_count; ++i) {
    if (new_index[i] == UINT32_MAX) continue;
    mesh.positions.push_back(soup.positions[i]);
    if (normals_usable) mesh.normals.push_back(glm::normalize(soup.normals[i]));
    mesh.colors.push_back(colors_present ? glm::clamp(soup.colors[i], 0.0f, 1.0f)
                                         : glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));
  }
  if (!normals_usable) mesh.normals = vertex_normals(mesh.positions, mesh.triangles);
  appearance.finish(&soup, &mesh);

  report.vertices = mesh.positions.size();
  report.faces = mesh.triangles.size();
  report.had_colors = colors_present;
  report.had_normals = normals_usable;
  report.objects = mesh.object_count();
  report.materials = mesh.materials.size();
  report.textures = mesh.textures.size();
  return result;
}

bool contains_binary_data(const std::vector<uint8_t>& bytes) {
  return std::find(bytes.begin(), bytes.end(), uint8_t(0)) != bytes.end();
}

}  // namespace relievo
