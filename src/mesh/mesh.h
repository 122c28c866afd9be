// Mesh: the painted triangle mesh every later stage reads. Plain data, no library types.
#pragma once

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/image.h"

namespace relievo {

/// How texture coordinates outside [0, 1] are folded back (the glTF / OpenGL wrap modes).
enum class TextureWrap { repeat, clamp, mirror };

/// Texel filtering (the glTF sampler's filters, reduced to what matters here): nearest or bilinear
/// within a level. Minification always goes through the mip chain, whatever the file asks.
enum class TextureFilter { nearest, linear };

/// KHR_texture_transform: uv' = translate(offset) · rotate(rotation) · scale(scale) · uv.
struct TextureTransform {
  glm::vec2 offset{0.0f};  ///< added last, in texture units
  float rotation = 0.0f;   ///< radians, counter-clockwise in uv space (as the extension defines it)
  glm::vec2 scale{1.0f};   ///< applied first
};

/// A tangent-space normal map (glTF normalTexture): RGB = (n + 1) / 2 with +x along increasing u, +y
/// toward decreasing v (up in the image) and +z along the surface normal; x and y scaled by `scale`.
struct NormalMap {
  int texture = -1;          ///< index into Mesh::textures (a data texture: MeshTexture::color false), -1 = none
  int texcoord = 0;          ///< which texture-coordinate set it reads
  float scale = 1.0f;        ///< glTF normalTexture.scale
  TextureTransform transform;
  TextureWrap wrap_s = TextureWrap::repeat, wrap_t = TextureWrap::repeat;
};

/// A surface material, reduced to the base colour: what the model looks like (its appearance).
struct MeshMaterial {
  std::string name;
  glm::vec4 base_color{1.0f};             ///< linear RGBA factor (glTF baseColorFactor, OBJ Kd)
  int texture = -1;                       ///< index into Mesh::textures, -1 = none (or it failed to load)
  int texcoord = 0;                       ///< which texture-coordinate set (Mesh::corner_texcoords) it reads
  TextureTransform transform;             ///< applied to the texture coordinates before sampling
  TextureWrap wrap_s = TextureWrap::repeat, wrap_t = TextureWrap::repeat;
  TextureFilter mag_filter = TextureFilter::linear;  ///< magnification
  TextureFilter min_filter = TextureFilter::linear;  ///< within a mip level when minifying
  NormalMap normal_map{};                            ///< tangent-space normals on the surface (texture -1: none)
};

/// A decoded base-colour image.
struct MeshTexture {
  std::string source;            ///< where it came from: the file path, or "image N" of a glTF for embedded ones
  Image<glm::u8vec4> image;      ///< RGBA8 as stored (colour: RGB sRGB-encoded, alpha linear), row 0 at v = 0
  std::vector<Image<glm::u8vec4>> mips;  ///< levels 1, 2, … (halved each), built by build_mips; may be empty
  /// Levels 0, 1, … (image, then mips) decoded once to linear RGBA, so that sampling reads texels without
  /// an sRGB decode; built by build_mips with the mips; may be empty (a sampler then decodes its own).
  /// 16 bytes a texel: four times the size of image and mips together.
  std::vector<Image<glm::vec4>> linear_levels{};
  /// True for colour (RGB sRGB-encoded, decoded and averaged in linear light); false for data such as a
  /// normal map (every channel linear: value / 255).
  bool color = true;
};

/// An indexed triangle mesh with per-vertex normals and linear RGBA vertex colours.
/// The red channel is the artist's paint: detail (stroke density/size) and outline weight, in [0, 1].
struct Mesh {
  std::vector<glm::vec3> positions;    ///< #V model-space positions
  std::vector<glm::vec3> normals;      ///< #V unit vertex normals (angle-weighted when computed)
  std::vector<glm::vec4> colors;       ///< #V linear RGBA in [0, 1]
  std::vector<glm::uvec3> triangles;   ///< #F counter-clockwise vertex indices
  std::vector<uint32_t> face_objects;  ///< #F object index per face (scene objects); empty = all object 0

  // Appearance (all empty for a model without materials). Texture coordinates follow glTF: (0, 0) is the
  // top-left corner of the image; readers of bottom-left formats (OBJ, PLY) flip v.
  /// Per texture-coordinate set: #F × 3 per-corner (u, v) (face f's corner k at [f][k]); per corner
  /// rather than per vertex because a file's uv seams split vertices that positions share.
  std::vector<std::vector<std::array<glm::vec2, 3>>> corner_texcoords;
  std::vector<int32_t> face_materials;  ///< #F index into materials, -1 = none; empty = no materials
  std::vector<MeshMaterial> materials;
  std::vector<MeshTexture> textures;

  size_t vertex_count() const { return positions.size(); }
  size_t face_count() const { return triangles.size(); }
  /// The object a face belongs to.
  uint32_t object_of(size_t face) const { return face_objects.empty() ? 0u : face_objects[face]; }
  /// Number of distinct objects (1 + the largest object index).
  uint32_t object_count() const;
  /// The material of a face, or nullptr.
  const MeshMaterial* material_of(size_t face) const {
    if (face >= face_materials.size()) return nullptr;
    const int32_t m = face_materials[face];
    return m >= 0 && size_t(m) < materials.size() ? &materials[size_t(m)] : nullptr;
  }
};

/// The centre and radius of a sphere containing every vertex (bounding-box centre; radius to the farthest).
struct BoundingSphere {
  glm::vec3 center{0.0f};
  float radius = 0.0f;
};
BoundingSphere bounding_sphere(const Mesh& mesh);

}  // namespace relievo
