// Textures and textured meshes built in code for the appearance tests: checkerboards of distinct cell
// colours, the textured quad, and the sRGB encoding the comparisons use.
#pragma once

#include <glm/glm.hpp>

#include <cmath>
#include <cstdint>
#include <vector>

#include "core/image.h"
#include "helpers.h"
#include "mesh/mesh.h"

namespace relievo::test {

/// The sRGB-encoded 8-bit colour of cell (i, j) of the test checkerboards: every cell differs.
inline glm::u8vec4 cell_color(int i, int j) {
  return glm::u8vec4(uint8_t(30 + 60 * i), uint8_t(30 + 60 * j), uint8_t(220 - 25 * (i + j)), 255);
}

/// A cells × cells checkerboard of cell_color, each cell `texels` × `texels`; cell (i, j) is column i,
/// row j from the top of the image.
inline Image<glm::u8vec4> checkerboard(int cells = 4, int texels = 16) {
  Image<glm::u8vec4> image(cells * texels, cells * texels);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) image(x, y) = cell_color(x / texels, y / texels);
  return image;
}

/// A black-and-white checkerboard of single texels, n × n.
inline Image<glm::u8vec4> fine_checkerboard(int n) {
  Image<glm::u8vec4> image(n, n);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) image(x, y) = (x + y) % 2 ? glm::u8vec4(255) : glm::u8vec4(0, 0, 0, 255);
  return image;
}

/// Linear [0, 1] → sRGB-encoded [0, 255] (not rounded).
inline float srgb_encoded(float linear) {
  linear = std::clamp(linear, 0.0f, 1.0f);
  return 255.0f * (linear <= 0.0031308f ? 12.92f * linear : 1.055f * std::pow(linear, 1.0f / 2.4f) - 0.055f);
}

/// make_quad(h) with texture coordinates spanning the image once: (-h, -h) at the image's bottom-left
/// (u, v) = (0, 1), (h, h) at its top-right (1, 0), and one material (index 0) on both faces, reading
/// texture 0 when the texture is given.
inline Mesh make_textured_quad(const Image<glm::u8vec4>& texture, float h = 1.0f) {
  Mesh quad = make_quad(h);
  std::vector<std::array<glm::vec2, 3>> uv;
  for (const glm::uvec3& t : quad.triangles) {
    std::array<glm::vec2, 3> corners{};
    for (int k = 0; k < 3; ++k) {
      const glm::vec3 p = quad.positions[t[k]];
      corners[size_t(k)] = glm::vec2(0.5f * (p.x / h + 1.0f), 0.5f * (1.0f - p.y / h));
    }
    uv.push_back(corners);
  }
  quad.corner_texcoords = {uv};
  MeshMaterial material;
  material.name = "checker";
  if (!texture.empty()) {
    material.texture = 0;
    quad.textures.push_back(MeshTexture{"checker", texture, {}});
  }
  quad.materials = {material};
  quad.face_materials.assign(quad.triangles.size(), 0);
  return quad;
}

}  // namespace relievo::test
