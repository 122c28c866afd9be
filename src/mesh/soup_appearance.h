// soup_appearance: carries a polygon soup's texture coordinates and materials through the finishing
// step's triangulation (internal to src/mesh, used by finish_polygon_soup).
#pragma once

#include <cstddef>
#include <span>
#include <vector>
#include <string>

#include "mesh/polygon_soup.h"

namespace relievo {

/// Collects the per-corner texture coordinates and per-face materials of the triangles that
/// finish_polygon_soup keeps. Call begin_face for every face of the soup, keep for every triangle kept
/// from it, and finish once.
class SoupAppearance {
 public:
  /// @throws InputError when the soup's appearance arrays do not match its faces and corners.
  SoupAppearance(const PolygonSoup& soup, const std::string& file);

  bool empty() const { return sets_.empty() && materials_ == nullptr; }
  /// The face about to be split: its index, the offset of its first corner and its vertex indices.
  void begin_face(size_t face, size_t first_corner, std::span<const uint32_t> polygon);
  /// A triangle of the current face (vertex indices, each one of the face's corners).
  void keep(const glm::uvec3& triangle);
  /// Moves the collected data, the materials and the textures (with their mip chains built) into the
  /// mesh; out-of-range material and texture indices become -1, and materials without face assignments
  /// apply material 0 to every face.
  void finish(PolygonSoup* soup, Mesh* mesh);

 private:
  std::vector<const std::vector<glm::vec2>*> sets_;  // the soup's texture-coordinate sets, set 0 first
  const std::vector<uint32_t>* materials_ = nullptr;
  size_t face_ = 0, first_corner_ = 0;
  std::span<const uint32_t> polygon_;
  std::vector<std::vector<std::array<glm::vec2, 3>>> corner_texcoords_;
  std::vector<int32_t> face_materials_;
};

}  // namespace relievo
