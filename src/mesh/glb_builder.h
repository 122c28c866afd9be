// GlbBuilder: assembles a binary glTF 2.0 file (GLB) from plain arrays — meshes, PBR or unlit materials,
// PNG textures, a node tree — and encodes it through tinygltf, so no tinygltf type leaves this file pair.
// Serves both the painted mesh's own GLB (save_glb.cpp) and the export stage's files.
// Every vertex attribute gets its own tightly packed, 4-byte aligned buffer view in the single binary
// buffer; POSITION accessors carry min/max; NORMALs are written normalised and COLOR_0 clamped to
// [0, 1]; images live in buffer views (image/png). tinygltf writes the JSON; the GLB container and its
// binary chunk are written here, straight from the one buffer (tinygltf's own GLB writer copies it whole).
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <glm/glm.hpp>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace relievo {

struct GlbMaterial {
  std::string name;
  glm::vec4 base_color{1.0f};  ///< linear RGBA baseColorFactor (multiplied by COLOR_0 and the texture)
  float metallic = 0.0f;       ///< metallicFactor in [0, 1]
  float roughness = 1.0f;      ///< roughnessFactor in [0, 1]
  bool unlit = false;          ///< KHR_materials_unlit: base colour only, no lighting
  bool double_sided = false;
  int base_color_texture = -1;  ///< index from add_png_texture (sRGB PNG), or −1
  int normal_texture = -1;      ///< index from add_png_texture (tangent-space normal PNG), or −1
};

/// One triangle list. Optional arrays are empty or have one entry per position.
struct GlbPrimitive {
  std::span<const glm::vec3> positions;    ///< POSITION (required, non-empty)
  std::span<const glm::vec3> normals;      ///< NORMAL (normalised on write; zero or NaN ones become +z)
  std::span<const glm::vec4> tangents;     ///< TANGENT (xyz unit, w = ±1 handedness)
  std::span<const glm::vec3> colors;       ///< COLOR_0, linear RGB in [0, 1] (clamped on write)
  std::span<const glm::vec2> texcoords;    ///< TEXCOORD_0
  std::span<const uint32_t> indices;       ///< 3 per triangle, counter-clockwise front faces
  int material = -1;                       ///< index from add_material, or −1 (glTF default material)
  std::span<const glm::vec4> colors_rgba;  ///< COLOR_0 as linear RGBA instead of colors (clamped on write)
};

/// What one exported file holds.
struct GlbReport {
  size_t nodes = 0;
  size_t meshes = 0;
  size_t vertices = 0;   ///< over all primitives
  size_t triangles = 0;  ///< over all primitives
  size_t bytes = 0;      ///< file size
  double ms = 0.0;       ///< build + encode + write
};

/// How add_merged_mesh takes the parts' arrays.
enum class GlbArrays {
  copied,      ///< into the builder at once
  referenced,  ///< read only when the file is encoded or written: they must stay alive and unchanged
};

class GlbBuilder {
 public:
  GlbBuilder();
  ~GlbBuilder();
  GlbBuilder(const GlbBuilder&) = delete;
  GlbBuilder& operator=(const GlbBuilder&) = delete;

  /// @returns the material index
  int add_material(const GlbMaterial& material);
  /// Embeds PNG bytes as an image with a linear-filtered, edge-clamped sampler. @returns the texture index
  int add_png_texture(std::span<const uint8_t> png, const std::string& name);
  /// @returns the mesh index. @throws GeometryError for mis-sized arrays or out-of-range indices.
  int add_mesh(const std::string& name, std::span<const GlbPrimitive> primitives);
  /// One mesh with a single primitive that joins `parts` one after the other (each part's indices shifted
  /// past the vertices before it). No joined copy of the arrays is made: `copied` writes them part by
  /// part into the binary buffer; `referenced` keeps only views of them and writes them, part by part,
  /// after everything else when the file is encoded or written (for meshes as large as the file, which
  /// would otherwise be held twice). Parts must have the same attributes and material.
  /// @returns the mesh index.
  /// @throws GeometryError as add_mesh, and for no parts, differing parts or over 2^32 vertices.
  int add_merged_mesh(const std::string& name, std::span<const GlbPrimitive> parts,
                      GlbArrays arrays = GlbArrays::copied);
  /// A node showing `mesh` (−1: none) at `translation`, with the given child nodes. @returns its index
  int add_node(const std::string& name, int mesh = -1, glm::vec3 translation = glm::vec3(0.0f),
               std::span<const int> children = {});
  /// Puts a node into the default scene's roots.
  void add_root(int node);

  /// Makes room for `bytes` more bytes of binary data (vertex arrays, indices, images, each rounded up to
  /// 4 bytes) at once. Optional: without it the buffer grows geometrically, which for one large mesh
  /// followed by small ones can leave twice the needed memory allocated.
  void reserve(size_t bytes);
  /// The binary bytes a primitive takes (its arrays, each rounded up to 4 bytes), for reserve().
  static size_t primitive_bytes(const GlbPrimitive& primitive);

  /// Counts of what was added so far (nodes, meshes, vertices, triangles).
  GlbReport counts() const;

  /// The GLB bytes. @throws IoError when tinygltf cannot serialise the model or the file would pass 4 GiB.
  /// Not for concurrent calls on one builder (the buffer steps aside while the JSON is written).
  std::vector<uint8_t> encode() const;
  /// The same bytes written atomically to path, the binary buffer straight from memory; returns the file
  /// size. @throws IoError (as encode, and when writing fails)
  size_t write(const std::filesystem::path& path) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace relievo
