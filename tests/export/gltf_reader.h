// Reads exported GLB files back with tinygltf for round-trip tests: counts and accessor bounds.
#pragma once

#include <tiny_gltf.h>

#include <cstring>
#include <filesystem>
#include <glm/glm.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace relievo::test {

/// Loads a GLB; throws std::runtime_error with tinygltf's messages when it fails or warns.
inline tinygltf::Model read_glb(const std::filesystem::path& path) {
  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string error, warning;
  if (!loader.LoadBinaryFromFile(&model, &error, &warning, path.string()))
    throw std::runtime_error("tinygltf cannot read " + path.string() + ": " + error);
  if (!warning.empty()) throw std::runtime_error("tinygltf warns on " + path.string() + ": " + warning);
  return model;
}

/// The elements of a float accessor (VEC2/VEC3/VEC4 as glm vectors of N components).
template <class Vec>
std::vector<Vec> read_accessor(const tinygltf::Model& model, int index) {
  const tinygltf::Accessor& accessor = model.accessors.at(size_t(index));
  const tinygltf::BufferView& view = model.bufferViews.at(size_t(accessor.bufferView));
  const tinygltf::Buffer& buffer = model.buffers.at(size_t(view.buffer));
  const size_t stride = view.byteStride ? view.byteStride : sizeof(Vec);
  std::vector<Vec> values(accessor.count);
  for (size_t i = 0; i < accessor.count; ++i)
    std::memcpy(&values[i], buffer.data.data() + view.byteOffset + accessor.byteOffset + i * stride,
                sizeof(Vec));
  return values;
}

/// The indices of a primitive (unsigned int, short or byte).
inline std::vector<uint32_t> read_indices(const tinygltf::Model& model,
                                          const tinygltf::Primitive& primitive) {
  const tinygltf::Accessor& accessor = model.accessors.at(size_t(primitive.indices));
  const tinygltf::BufferView& view = model.bufferViews.at(size_t(accessor.bufferView));
  const unsigned char* data =
      model.buffers.at(size_t(view.buffer)).data.data() + view.byteOffset + accessor.byteOffset;
  std::vector<uint32_t> indices(accessor.count);
  for (size_t i = 0; i < accessor.count; ++i) {
    switch (accessor.componentType) {
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        std::memcpy(&indices[i], data + 4 * i, 4);
        break;
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        uint16_t v;
        std::memcpy(&v, data + 2 * i, 2);
        indices[i] = v;
        break;
      }
      default:
        indices[i] = data[i];
    }
  }
  return indices;
}

/// The mesh of the first node named `name`, or −1.
inline int mesh_of_node(const tinygltf::Model& model, const std::string& name) {
  for (const tinygltf::Node& node : model.nodes)
    if (node.name == name) return node.mesh;
  return -1;
}

}  // namespace relievo::test
