#include "mesh/save_obj.h"

#include <cstdio>
#include <map>
#include <utility>

#include "core/error.h"
#include "core/file_io.h"

namespace relievo {

namespace {

std::string material_name(const Mesh& mesh, size_t m) {
  const std::string& name = mesh.materials[m].name;
  return name.empty() || name.find_first_of(" \t\r\n") != std::string::npos ? "material_" + std::to_string(m) : name;
}

void append(std::string* out, const char* format, auto... values) {
  char line[256];
  const int n = std::snprintf(line, sizeof(line), format, values...);
  if (n > 0) out->append(line, size_t(std::min(n, int(sizeof(line)) - 1)));
}

}  // namespace

std::string encode_obj(const Mesh& mesh, const std::string& mtl_name) {
  std::string out = "# painted mesh: v x y z r g b (linear colours; red = detail)\n";
  const bool materials = !mesh.materials.empty() && mesh.face_materials.size() == mesh.triangles.size();
  if (materials) out += "mtllib " + mtl_name + "\n";
  for (size_t i = 0; i < mesh.positions.size(); ++i) {
    const glm::vec3 p = mesh.positions[i];
    const glm::vec4 c = i < mesh.colors.size() ? mesh.colors[i] : glm::vec4(0.5f);
    append(&out, "v %.9g %.9g %.9g %.6f %.6f %.6f\n", double(p.x), double(p.y), double(p.z), double(c.r),
           double(c.g), double(c.b));
  }
  const bool texcoords = !mesh.corner_texcoords.empty() && mesh.corner_texcoords[0].size() == mesh.triangles.size();
  std::map<std::pair<float, float>, size_t> vt_index;
  std::vector<std::array<size_t, 3>> corners(texcoords ? mesh.triangles.size() : 0);
  for (size_t f = 0; f < corners.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      const glm::vec2 uv = mesh.corner_texcoords[0][f][size_t(k)];
      const auto [it, added] = vt_index.emplace(std::make_pair(uv.x, uv.y), vt_index.size() + 1);
      if (added) append(&out, "vt %.9g %.9g\n", double(uv.x), double(1.0f - uv.y));
      corners[f][size_t(k)] = it->second;
    }
  int32_t current = -2;
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    if (materials && mesh.face_materials[f] != current) {
      current = mesh.face_materials[f];
      out += current >= 0 && size_t(current) < mesh.materials.size() ? "usemtl " + material_name(mesh, size_t(current)) + "\n"
                                                                     : "usemtl none\n";
    }
    const glm::uvec3 t = mesh.triangles[f] + glm::uvec3(1);
    if (texcoords)
      append(&out, "f %u/%zu %u/%zu %u/%zu\n", t.x, corners[f][0], t.y, corners[f][1], t.z, corners[f][2]);
    else
      append(&out, "f %u %u %u\n", t.x, t.y, t.z);
  }
  return out;
}

std::string encode_mtl(const Mesh& mesh, const std::filesystem::path& folder) {
  std::string out;
  for (size_t m = 0; m < mesh.materials.size(); ++m) {
    const MeshMaterial& material = mesh.materials[m];
    out += "newmtl " + material_name(mesh, m) + "\n";
    append(&out, "Kd %.6f %.6f %.6f\n", double(material.base_color.r), double(material.base_color.g),
           double(material.base_color.b));
    if (material.texture >= 0 && size_t(material.texture) < mesh.textures.size()) {
      std::error_code error;
      const std::filesystem::path source(mesh.textures[size_t(material.texture)].source);
      const std::filesystem::path relative =
          std::filesystem::absolute(source, error).lexically_relative(std::filesystem::absolute(folder, error));
      out += "map_Kd " + (relative.empty() ? source : relative).generic_string() + "\n";
    }
  }
  return out;
}

void save_obj(const std::filesystem::path& path, const Mesh& mesh) {
  const bool materials = !mesh.materials.empty() && mesh.face_materials.size() == mesh.triangles.size();
  std::filesystem::path mtl = path;
  mtl.replace_extension(".mtl");
  if (materials) write_file_atomic(mtl, encode_mtl(mesh, path.parent_path().empty() ? "." : path.parent_path()));
  write_file_atomic(path, encode_obj(mesh, mtl.filename().string()));
}

}  // namespace relievo
