// gltf_materials: the appearance part of the glTF reader (internal to src/mesh, used by load_gltf.cpp):
// images captured instead of decoded by tinygltf, the materials' base colours and textures, and the
// per-corner texture coordinates and per-face materials of each primitive. (load_gltf.cpp confines
// tinygltf's file access to the model's folder.)
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "mesh/polygon_soup.h"

namespace tinygltf {
class Model;
class TinyGLTF;
struct Primitive;
}  // namespace tinygltf

namespace relievo {

/// The images of one glTF file as tinygltf hands them over (undecoded).
class GltfImages {
 public:
  /// @param folder  the model's folder ("" for the working directory)
  explicit GltfImages(std::filesystem::path folder);
  GltfImages(const GltfImages&) = delete;
  GltfImages& operator=(const GltfImages&) = delete;

  /// Installs the image capture on the loader (instead of tinygltf's decoder).
  void attach(tinygltf::TinyGLTF* loader);

  /// Reads the materials (base colour and normal map) and decodes the images they use into
  /// soup->materials and soup->textures (normal maps as data textures). An
  /// image that is missing, refused, unreadable, undecodable or too large becomes one warning in
  /// soup->warnings and its materials keep their factor.
  void read_materials(const tinygltf::Model& model, PolygonSoup* soup) const;

  /// Removes tinygltf's own lines about images it could not load from its warning text (read_materials
  /// reports them, with the reason).
  static std::string without_image_warnings(const std::string& warnings);

 private:
  static bool capture(void* self, int index, const unsigned char* bytes, int size);
  // The soup's texture of glTF texture `index` (colour, or data for a normal map), decoded once per image
  // and kind; -1 with a warning starting with `label` when it has no usable image, -1 for index -1.
  int texture_of(const tinygltf::Model& model, int index, bool color, const std::string& label, PolygonSoup* soup,
                 std::map<std::pair<int, bool>, int>* decoded_images) const;
  int texture_of_image(const tinygltf::Model& model, int source, bool color, PolygonSoup* soup,
                       std::map<std::pair<int, bool>, int>* decoded_images) const;
  std::vector<uint8_t> image_bytes(const tinygltf::Model& model, int index, std::string* problem) const;

  std::filesystem::path folder_;
  std::vector<std::vector<uint8_t>> captured_;  // by image index: bytes of data-URI and external images
};

/// Reads an accessor of a primitive, bounds-checked, as doubles (the reader's own accessor reader).
using AccessorReader = std::function<std::vector<double>(int accessor, const std::string& what)>;

/// The texture coordinates and material of one primitive's faces, appended to a soup face by face.
class GltfPrimitiveAppearance {
 public:
  /// @param sets  how many TEXCOORD_n sets the materials read (0 = none); missing ones read as (0, 0)
  /// @throws InputError when a TEXCOORD_n accessor is malformed or its count differs from `vertices`
  GltfPrimitiveAppearance(const tinygltf::Primitive& primitive, size_t vertices, int sets,
                          const AccessorReader& read, const std::string& file, const std::string& what);
  /// Appends the corners' coordinates (vertex indices within the primitive) and the face's material.
  void add_face(PolygonSoup* soup, uint64_t a, uint64_t b, uint64_t c) const;

 private:
  std::vector<std::vector<glm::vec2>> texcoords_;  // by set: one per vertex of the primitive
  int32_t material_ = -1;
};

/// How many texture-coordinate sets the model's materials read (1 + the largest texCoord in use).
int gltf_texcoord_sets(const tinygltf::Model& model);

}  // namespace relievo
