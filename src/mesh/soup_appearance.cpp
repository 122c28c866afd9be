#include "mesh/soup_appearance.h"

#include <algorithm>

#include "core/error.h"
#include "mesh/texture.h"

namespace relievo {

SoupAppearance::SoupAppearance(const PolygonSoup& soup, const std::string& file) {
  const auto check = [&](const std::vector<glm::vec2>& set) {
    if (set.size() != soup.corners.size())
      throw InputError(file, "texture coordinates for " + std::to_string(set.size()) + " of " +
                                 std::to_string(soup.corners.size()) + " face corners");
    sets_.push_back(&set);
  };
  if (!soup.corner_texcoords.empty()) {
    check(soup.corner_texcoords);
    for (const std::vector<glm::vec2>& set : soup.extra_corner_texcoords) check(set);
    corner_texcoords_.resize(sets_.size());
  }
  if (!soup.face_materials.empty() && !soup.materials.empty()) {
    if (soup.face_materials.size() != soup.face_sizes.size())
      throw InputError(file, "materials for " + std::to_string(soup.face_materials.size()) + " of " +
                                 std::to_string(soup.face_sizes.size()) + " faces");
    materials_ = &soup.face_materials;
  }
}

void SoupAppearance::begin_face(size_t face, size_t first_corner, std::span<const uint32_t> polygon) {
  face_ = face;
  first_corner_ = first_corner;
  polygon_ = polygon;
}

void SoupAppearance::keep(const glm::uvec3& triangle) {
  if (materials_) {
    const uint32_t m = (*materials_)[face_];
    face_materials_.push_back(m == UINT32_MAX || m > uint32_t(INT32_MAX) ? -1 : int32_t(m));
  }
  if (sets_.empty()) return;
  // The triangle's corners are corners of the face: find each one's position in it (the first one with
  // that vertex; a face that visits a vertex twice cannot tell its two corners apart).
  std::array<size_t, 3> corner{};
  for (int k = 0; k < 3; ++k) {
    const auto it = std::find(polygon_.begin(), polygon_.end(), triangle[k]);
    corner[size_t(k)] = first_corner_ + size_t(it == polygon_.end() ? 0 : it - polygon_.begin());
  }
  for (size_t set = 0; set < sets_.size(); ++set) {
    const std::vector<glm::vec2>& uv = *sets_[set];
    corner_texcoords_[set].push_back({uv[corner[0]], uv[corner[1]], uv[corner[2]]});
  }
}

void SoupAppearance::finish(PolygonSoup* soup, Mesh* mesh) {
  mesh->corner_texcoords = std::move(corner_texcoords_);
  mesh->face_materials = std::move(face_materials_);
  mesh->materials = std::move(soup->materials);
  mesh->textures = std::move(soup->textures);
  const int textures = int(mesh->textures.size());
  for (MeshMaterial& material : mesh->materials) {
    if (material.texture >= textures || material.texture < -1) material.texture = -1;
    if (material.normal_map.texture >= textures || material.normal_map.texture < -1) material.normal_map.texture = -1;
  }
  for (int32_t& m : mesh->face_materials)
    if (m < -1 || m >= int32_t(mesh->materials.size())) m = -1;
  if (!mesh->materials.empty() && mesh->face_materials.empty() && !mesh->triangles.empty())
    mesh->face_materials.assign(mesh->triangles.size(), 0);
  for (MeshTexture& texture : mesh->textures)
    if (texture.mips.empty()) build_mips(&texture);
}

}  // namespace relievo
