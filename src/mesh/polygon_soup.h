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

struct PolygonSoup {
  std::vector<glm::vec3> positions;    ///< #V
  std::vector<glm::vec3> normals;      ///< #V or empty (then computed)
  std::vector<glm::vec4> colors;       ///< #V linear RGBA in [0, 1], or empty (then grey 0.5)
  std::vector<int64_t> corners;        ///< vertex indices of all faces, face after face (unchecked)
  std::vector<uint32_t> face_sizes;    ///< #faces corner counts (>= 3 expected; fewer is an error)
  std::vector<uint32_t> face_objects;  ///< #faces object indices, or empty (all object 0)
  /// Appearance (see Mesh): per texture-coordinate set, one (u, v) per entry of `corners` (top-left
  /// origin), or empty; material index per face (-1 none), or empty; the materials and their textures.
  std::vector<std::vector<glm::vec2>> corner_texcoords;
  std::vector<int32_t> face_materials;
  std::vector<MeshMaterial> materials;
  std::vector<MeshTexture> textures;
  size_t faces_dropped = 0;            ///< faces the reader already discarded as degenerate
  std::vector<std::string> warnings;   ///< non-fatal reader messages, one line each

  void add_face(std::initializer_list<int64_t> face) {
    corners.insert(corners.end(), face.begin(), face.end());
    face_sizes.push_back(uint32_t(face.size()));
  }
};

/// Validates and finishes a decoded file. @p file names the file in error messages, @p format goes into
/// the report. @throws InputError: non-finite coordinates, out-of-range indices, faces with fewer than
/// three corners, no faces, only degenerate faces.
LoadedMesh finish_polygon_soup(PolygonSoup soup, const std::string& file, const std::string& format);

// The format readers (one source file each). @p file names the file in error messages.
PolygonSoup read_obj(const std::vector<uint8_t>& bytes, const std::string& file);  // load_openmesh.cpp
PolygonSoup read_ply(const std::vector<uint8_t>& bytes, const std::string& file);  // load_ply.cpp
PolygonSoup read_off(const std::vector<uint8_t>& bytes, const std::string& file);  // load_off.cpp
PolygonSoup read_stl(const std::vector<uint8_t>& bytes, const std::string& file);  // load_stl.cpp
/// glTF (JSON, with buffers in data URIs or beside the file) or GLB; @p path locates external buffers.
PolygonSoup read_gltf(const std::vector<uint8_t>& bytes, const std::string& path,
                      bool binary);  // load_gltf.cpp

/// True when the bytes contain a NUL byte, which no text mesh format has (random or binary data).
bool contains_binary_data(const std::vector<uint8_t>& bytes);

}  // namespace relievo
