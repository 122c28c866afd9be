#include "mesh/save.h"

#include "mesh/save_obj.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <string>

#include "core/error.h"
#include "core/file_io.h"
#include "mesh/normals.h"
#include "mesh/save_detail.h"

namespace relievo {

namespace {

template <class T>
void append(std::vector<uint8_t>* bytes, T value) {  // little-endian hosts only, as the PLY header says
  uint8_t raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));
  bytes->insert(bytes->end(), raw, raw + sizeof(T));
}

uint8_t unorm8(float value) {
  return uint8_t(std::lround(std::clamp(value, 0.0f, 1.0f) * 255.0f));
}

}  // namespace

CompleteMesh complete_mesh(const Mesh& mesh) {
  const size_t n = mesh.positions.size();
  if (!mesh.normals.empty() && mesh.normals.size() != n)
    throw GeometryError("cannot save the mesh: " + std::to_string(mesh.normals.size()) + " normals for " +
                        std::to_string(n) + " vertices");
  if (!mesh.colors.empty() && mesh.colors.size() != n)
    throw GeometryError("cannot save the mesh: " + std::to_string(mesh.colors.size()) + " colours for " +
                        std::to_string(n) + " vertices");
  if (!mesh.face_objects.empty() && mesh.face_objects.size() != mesh.triangles.size())
    throw GeometryError("cannot save the mesh: face object count differs from the face count");
  for (const glm::uvec3& t : mesh.triangles)
    if (t.x >= n || t.y >= n || t.z >= n)
      throw GeometryError("cannot save the mesh: a face index is out of range");
  CompleteMesh complete{mesh.normals, mesh.colors};
  if (complete.normals.empty()) complete.normals = vertex_normals(mesh.positions, mesh.triangles);
  if (complete.colors.empty()) complete.colors.assign(n, glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));
  return complete;
}

std::vector<uint8_t> encode_ply(const Mesh& mesh) {
  const CompleteMesh complete = complete_mesh(mesh);
  const bool with_objects = mesh.object_count() > 1;
  std::string header = "ply\nformat binary_little_endian 1.0\ncomment written by Relievo\n";
  header += "element vertex " + std::to_string(mesh.positions.size()) + "\n";
  for (const char* name : {"x", "y", "z", "nx", "ny", "nz"})
    header += std::string("property float ") + name + "\n";
  for (const char* name : {"red", "green", "blue", "alpha"})
    header += std::string("property uchar ") + name + "\n";
  header += "element face " + std::to_string(mesh.triangles.size()) + "\n";
  header += "property list uchar uint vertex_indices\n";
  if (with_objects) header += "property uint object\n";
  header += "end_header\n";

  std::vector<uint8_t> bytes(header.begin(), header.end());
  bytes.reserve(bytes.size() + mesh.positions.size() * 28 + mesh.triangles.size() * 17);
  for (size_t i = 0; i < mesh.positions.size(); ++i) {
    for (int k = 0; k < 3; ++k) append(&bytes, mesh.positions[i][k]);
    for (int k = 0; k < 3; ++k) append(&bytes, complete.normals[i][k]);
    for (int k = 0; k < 4; ++k) bytes.push_back(unorm8(complete.colors[i][k]));
  }
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    bytes.push_back(3);
    for (int k = 0; k < 3; ++k) append(&bytes, uint32_t(mesh.triangles[f][k]));
    if (with_objects) append(&bytes, mesh.object_of(f));
  }
  return bytes;
}

void save_mesh(const std::filesystem::path& path, const Mesh& mesh) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  if (extension == ".ply")
    write_file_atomic(path, encode_ply(mesh));
  else if (extension == ".glb")
    write_file_atomic(path, encode_glb(mesh));
  else if (extension == ".obj")
    save_obj(path, mesh);
  else
    throw InputError(path.string(), "cannot write '" + extension + "' files (expected .ply, .glb or .obj)");
}

}  // namespace relievo
