// Inputs of the pen-and-ink tests built in code: a UV sphere whose (u, v) are (longitude, latitude), its
// OBJ file, and the drawing of a mesh through the real canvas and penink stages.
#pragma once

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "canvas/render_canvas.h"
#include "helpers.h"
#include "mesh/mesh.h"
#include "penink/penink.h"
#include "vector/polygon_raster.h"

namespace relievo::test {

/// A UV sphere of `rings` latitude bands and `segments` longitude bands, the seam's vertices doubled so
/// that every face's uvs are continuous: u = longitude / 2π in [0, 1], v = polar angle / π (0 at +y).
inline Mesh make_uv_sphere(float radius = 1.0f, int rings = 48, int segments = 96) {
  Mesh m;
  const float pi = std::numbers::pi_v<float>;
  std::vector<glm::vec2> uv;
  for (int r = 0; r <= rings; ++r)
    for (int s = 0; s <= segments; ++s) {
      const float theta = pi * float(r) / float(rings), phi = 2.0f * pi * float(s) / float(segments);
      m.positions.push_back(radius * glm::vec3(std::sin(theta) * std::cos(phi), std::cos(theta),
                                               -std::sin(theta) * std::sin(phi)));
      uv.push_back({float(s) / float(segments), float(r) / float(rings)});
    }
  const auto at = [&](int r, int s) { return unsigned(r * (segments + 1) + s); };
  std::vector<std::array<glm::vec2, 3>> corners;
  const auto add = [&](unsigned a, unsigned b, unsigned c) {
    m.triangles.push_back({a, b, c});
    corners.push_back({uv[a], uv[b], uv[c]});
  };
  for (int r = 0; r < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      if (r > 0) add(at(r, s), at(r + 1, s), at(r, s + 1));
      if (r + 1 < rings) add(at(r, s + 1), at(r + 1, s), at(r + 1, s + 1));
    }
  m.corner_texcoords.push_back(std::move(corners));
  finish_radial(&m);
  return m;
}

/// Writes a mesh with one texture-coordinate set per vertex (corner uvs equal per vertex, as
/// make_uv_sphere's) as an OBJ with `v x y z r g b` and `vt` (v flipped to OBJ's bottom-left origin).
inline void write_uv_obj(const Mesh& mesh, const std::filesystem::path& path) {
  std::vector<glm::vec2> vertex_uv(mesh.positions.size());
  for (size_t f = 0; f < mesh.triangles.size(); ++f)
    for (int k = 0; k < 3; ++k) vertex_uv[mesh.triangles[f][k]] = mesh.corner_texcoords[0][f][size_t(k)];
  std::ofstream out(path);
  for (size_t i = 0; i < mesh.positions.size(); ++i) {
    const glm::vec3 p = mesh.positions[i];
    const glm::vec4 c = mesh.colors[i];
    out << "v " << p.x << ' ' << p.y << ' ' << p.z << ' ' << c.r << ' ' << c.g << ' ' << c.b << '\n';
    out << "vt " << vertex_uv[i].x << ' ' << 1.0f - vertex_uv[i].y << '\n';
  }
  for (const glm::uvec3& t : mesh.triangles)
    out << "f " << t.x + 1 << '/' << t.x + 1 << ' ' << t.y + 1 << '/' << t.y + 1 << ' ' << t.z + 1 << '/'
        << t.z + 1 << '\n';
}

/// The canvas penink draws on: surface layers on, the default framing (perspective) at `size`.
inline CanvasResult penink_canvas(const Mesh& mesh, int size, float pitch = 15.0f) {
  CanvasParams params;
  params.width = size;
  params.framing.pitch_degrees = pitch;
  params.surface_layers = true;
  return render_canvas(mesh, params);
}

}  // namespace relievo::test
