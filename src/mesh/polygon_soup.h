// PolygonSoup: what a format reader hands to the common finishing step (internal to src/mesh).
// Readers only decode; finish_polygon_soup validates, triangulates, drops degenerate faces, fills
// missing normals and colours, and writes the report, so every format obeys the same rules.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <initializer_list>
#include <string>
#include <vector>

#include "mesh/load.h"

namespace relievo {

/// Ceilings every reader enforces before it allocates for a count read from a file (documented in
/// load.h): vertices and triangles of the finished mesh (after glTF instancing and polygon splitting),
/// corners of one polygon, and glTF node instances walked.
inline constexpr size_t kMaxVertices = 50'000'000;
inline constexpr size_t kMaxTriangles = 50'000'000;
inline constexpr size_t kMaxPolygonCorners = 65'536;
inline constexpr size_t kMaxNodeInstances = 1'000'000;

struct PolygonSoup {
  std::vector<glm::vec3> positions;    ///< #V
  std::vector<glm::vec3> normals;      ///< #V or empty (then computed)
  std::vector<glm::vec4> colors;       ///< #V linear RGBA in [0, 1], or empty (then grey 0.5)
  std::vector<int64_t> corners;        ///< vertex indices of all faces, face after face (unchecked)
  std::vector<uint32_t> face_sizes;    ///< #faces corner counts (>= 3 expected; fewer is an error)
  std::vector<uint32_t> face_objects;  ///< #faces object indices, or empty (all object 0)
  /// Texture coordinates per corner (set 0: OBJ `vt`, glTF TEXCOORD_0), parallel to corners, or empty.
  /// read_obj and read_ply leave them as in the file (bottom-left origin), read_obj_materials and
  /// read_ply_materials flip them;
  /// glTF's are top-left already. Corners without one in a file that has some are (0, 0).
  std::vector<glm::vec2> corner_texcoords;
  std::vector<std::vector<glm::vec2>> extra_corner_texcoords;  ///< sets 1, 2, … (glTF), each parallel to corners
  std::vector<std::string> material_libraries;  ///< OBJ `mtllib` file names, in file order
  std::vector<std::string> material_names;      ///< OBJ `usemtl` names, each once, in order of first use
  /// #faces index into material_names (OBJ) or materials (UINT32_MAX: none), or empty when there is none.
  std::vector<uint32_t> face_materials;
  std::vector<std::string> texture_files;  ///< PLY `comment TextureFile NAME` names, in file order
  std::vector<MeshMaterial> materials;  ///< what face_materials refers to once materials are read
  std::vector<MeshTexture> textures;    ///< the materials' decoded textures
  size_t faces_dropped = 0;           ///< faces the reader already discarded as degenerate
  std::vector<std::string> warnings;  ///< non-fatal reader messages, one line each

  void add_face(std::initializer_list<int64_t> face) {
    corners.insert(corners.end(), face.begin(), face.end());
    face_sizes.push_back(uint32_t(face.size()));
  }
};

/// Validates and finishes a decoded file. @p file names the file in error messages, @p format goes into
/// the report. @throws InputError: non-finite coordinates, out-of-range indices, faces with fewer than
/// three or more than kMaxPolygonCorners corners, non-convex polygons of more than kMaxSplitCorners
/// corners, more than kMaxVertices vertices or kMaxTriangles triangles, no faces, only degenerate faces.
LoadedMesh finish_polygon_soup(PolygonSoup soup, const std::string& file, const std::string& format);

// The format readers (one source file each). @p file names the file in error messages.
PolygonSoup read_obj(const std::vector<uint8_t>& bytes, const std::string& file);  // load_obj.cpp
PolygonSoup read_ply(const std::vector<uint8_t>& bytes, const std::string& file);  // load_ply.cpp
PolygonSoup read_off(const std::vector<uint8_t>& bytes, const std::string& file);  // load_off.cpp
PolygonSoup read_stl(const std::vector<uint8_t>& bytes, const std::string& file);  // load_stl.cpp
/// glTF (JSON, with buffers in data URIs or beside the file) or GLB; @p path locates external buffers.
PolygonSoup read_gltf(const std::vector<uint8_t>& bytes, const std::string& path,
                      bool binary);  // load_gltf.cpp

/// The count of `what` read from a file, refused (InputError "<what>: <count> exceeds the limit of
/// <limit>") when above @p limit, so that nothing is allocated for it.
void check_limit(uint64_t count, uint64_t limit, const std::string& what, const std::string& file);

/// True when the bytes contain a NUL byte, which no text mesh format has (random or binary data).
bool contains_binary_data(const std::vector<uint8_t>& bytes);

}  // namespace relievo
