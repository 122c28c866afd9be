// GLB writer over tinygltf (Debian's shared library; no TINYGLTF_IMPLEMENTATION here).
#include <tiny_gltf.h>

#include <algorithm>
#include <cstring>
#include <sstream>

#include "core/error.h"
#include "mesh/save.h"
#include "mesh/save_detail.h"

namespace relievo {

namespace {

class GlbBuilder {
 public:
  GlbBuilder() {
    model_.asset.version = "2.0";
    model_.asset.generator = "Relievo";
    model_.buffers.emplace_back();
    model_.scenes.emplace_back();
    model_.defaultScene = 0;
  }

  // Appends one object's vertices and triangles as a mesh instanced by a node of the scene.
  void add_object(const std::vector<glm::vec3>& positions, const std::vector<glm::vec3>& normals,
                  const std::vector<glm::vec4>& colors, const std::vector<uint32_t>& indices) {
    tinygltf::Primitive primitive;
    primitive.mode = TINYGLTF_MODE_TRIANGLES;
    primitive.attributes["POSITION"] =
        add_accessor(positions.data(), positions.size(), TINYGLTF_TYPE_VEC3, 12, true);
    primitive.attributes["NORMAL"] =
        add_accessor(normals.data(), normals.size(), TINYGLTF_TYPE_VEC3, 12, true);
    primitive.attributes["COLOR_0"] =
        add_accessor(colors.data(), colors.size(), TINYGLTF_TYPE_VEC4, 16, true);
    primitive.indices = add_accessor(indices.data(), indices.size(), TINYGLTF_TYPE_SCALAR, 4, false);
    tinygltf::Accessor& position_accessor = model_.accessors[size_t(primitive.attributes["POSITION"])];
    glm::vec3 lo(positions.front()), hi(positions.front());
    for (const glm::vec3& p : positions) {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
    position_accessor.minValues = {lo.x, lo.y, lo.z};
    position_accessor.maxValues = {hi.x, hi.y, hi.z};

    tinygltf::Mesh mesh;
    mesh.primitives.push_back(primitive);
    model_.meshes.push_back(mesh);
    tinygltf::Node node;
    node.mesh = int(model_.meshes.size() - 1);
    model_.nodes.push_back(node);
    model_.scenes[0].nodes.push_back(int(model_.nodes.size() - 1));
  }

  std::vector<uint8_t> encode() {
    std::ostringstream stream;
    tinygltf::TinyGLTF writer;
    if (!writer.WriteGltfSceneToStream(&model_, stream, false, true)) throw IoError("the GLB writer failed");
    const std::string bytes = stream.str();
    return {bytes.begin(), bytes.end()};
  }

 private:
  // A tightly packed buffer view plus an accessor over it; returns the accessor index.
  int add_accessor(const void* data, size_t count, int type, size_t element_size, bool is_vertex_data) {
    std::vector<unsigned char>& buffer = model_.buffers[0].data;
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = buffer.size();
    view.byteLength = count * element_size;
    view.target = is_vertex_data ? TINYGLTF_TARGET_ARRAY_BUFFER : TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER;
    const auto* bytes = static_cast<const unsigned char*>(data);
    buffer.insert(buffer.end(), bytes, bytes + view.byteLength);  // every element size is a multiple of 4
    model_.bufferViews.push_back(view);

    tinygltf::Accessor accessor;
    accessor.bufferView = int(model_.bufferViews.size() - 1);
    accessor.byteOffset = 0;
    accessor.componentType =
        is_vertex_data ? TINYGLTF_COMPONENT_TYPE_FLOAT : TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    accessor.count = count;
    accessor.type = type;
    model_.accessors.push_back(accessor);
    return int(model_.accessors.size() - 1);
  }

  tinygltf::Model model_;
};

}  // namespace

std::vector<uint8_t> encode_glb(const Mesh& mesh) {
  const CompleteMesh complete = complete_mesh(mesh);
  if (mesh.triangles.empty()) throw GeometryError("cannot save a mesh without faces as GLB");
  GlbBuilder builder;
  // One mesh per object over the vertices its faces use, kept in their original order (a vertex shared by
  // two objects is repeated).
  std::vector<std::vector<size_t>> faces_of(mesh.object_count());
  for (size_t f = 0; f < mesh.triangles.size(); ++f) faces_of[mesh.object_of(f)].push_back(f);
  std::vector<uint32_t> local(mesh.positions.size());
  for (const std::vector<size_t>& faces : faces_of) {
    if (faces.empty()) continue;
    std::vector<uint32_t> used;
    used.reserve(faces.size() * 3);
    for (size_t f : faces)
      for (int k = 0; k < 3; ++k) used.push_back(mesh.triangles[f][k]);
    std::sort(used.begin(), used.end());
    used.erase(std::unique(used.begin(), used.end()), used.end());
    std::vector<glm::vec3> positions, normals;
    std::vector<glm::vec4> colors;
    for (uint32_t v : used) {
      local[v] = uint32_t(positions.size());
      positions.push_back(mesh.positions[v]);
      normals.push_back(complete.normals[v]);
      colors.push_back(glm::clamp(complete.colors[v], 0.0f, 1.0f));
    }
    std::vector<uint32_t> indices;
    indices.reserve(faces.size() * 3);
    for (size_t f : faces)
      for (int k = 0; k < 3; ++k) indices.push_back(local[mesh.triangles[f][k]]);
    builder.add_object(positions, normals, colors, indices);
  }
  return builder.encode();
}

}  // namespace relievo
