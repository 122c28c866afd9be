// The painted mesh as GLB, through the shared GlbBuilder: one glTF mesh and node per object.
#include <algorithm>
#include <string>

#include "core/error.h"
#include "mesh/glb_builder.h"
#include "mesh/save.h"
#include "mesh/save_detail.h"

namespace relievo {

std::vector<uint8_t> encode_glb(const Mesh& mesh) {
  const CompleteMesh complete = complete_mesh(mesh);
  if (mesh.triangles.empty()) throw GeometryError("cannot save a mesh without faces as GLB");
  GlbBuilder builder;
  // One mesh per object over the vertices its faces use, kept in their original order (a vertex shared by
  // two objects is repeated).
  std::vector<std::vector<size_t>> faces_of(mesh.object_count());
  for (size_t f = 0; f < mesh.triangles.size(); ++f) faces_of[mesh.object_of(f)].push_back(f);
  std::vector<uint32_t> local(mesh.positions.size());
  for (size_t object = 0; object < faces_of.size(); ++object) {
    const std::vector<size_t>& faces = faces_of[object];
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
      colors.push_back(complete.colors[v]);
    }
    std::vector<uint32_t> indices;
    indices.reserve(faces.size() * 3);
    for (size_t f : faces)
      for (int k = 0; k < 3; ++k) indices.push_back(local[mesh.triangles[f][k]]);
    GlbPrimitive primitive;
    primitive.positions = positions;
    primitive.normals = normals;
    primitive.colors_rgba = colors;
    primitive.indices = indices;
    const std::string name = "object " + std::to_string(object);
    builder.add_root(builder.add_node(name, builder.add_mesh(name, {&primitive, 1})));
  }
  return builder.encode();
}

}  // namespace relievo
