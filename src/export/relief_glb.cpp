#include "export/relief_glb.h"

#include <string>
#include <vector>

#include "core/png.h"
#include "core/report.h"

namespace relievo {
namespace {

// A stroke mesh as a primitive (views of its arrays).
GlbPrimitive stroke_primitive(const StrokeMesh& mesh, int material) {
  GlbPrimitive p;
  p.positions = mesh.positions;
  p.normals = mesh.normals;
  p.colors = mesh.colors;
  p.indices = std::span<const uint32_t>(reinterpret_cast<const uint32_t*>(mesh.triangles.data()),
                                        3 * mesh.triangles.size());
  p.material = material;
  return p;
}

int style_material(GlbBuilder& glb, const std::string& name, const MaterialPreset& material,
                   int base_texture = -1, int normal_texture = -1) {
  GlbMaterial m;
  m.name = name;
  m.metallic = material.pbr_metallic;
  m.roughness = material.pbr_roughness;
  m.base_color_texture = base_texture;
  m.normal_texture = normal_texture;
  return glb.add_material(m);
}

// A quad over [0, 1] × [0, aspect] at height z, facing +z, with texture coordinates (v down, as images).
int add_plane(GlbBuilder& glb, const std::string& name, float aspect, float z, int material, bool textured) {
  const std::vector<glm::vec3> positions = {{0, 0, z}, {1, 0, z}, {1, aspect, z}, {0, aspect, z}};
  const std::vector<glm::vec3> normals(4, glm::vec3(0, 0, 1));
  const std::vector<glm::vec4> tangents(4,
                                        glm::vec4(1, 0, 0, 1));  // +u = +x, bitangent n × t = +y (image up)
  const std::vector<glm::vec2> uv = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};
  const std::vector<uint32_t> indices = {0, 1, 2, 0, 2, 3};
  GlbPrimitive p{positions, normals, {}, {}, {}, indices, material, {}};
  if (textured) {
    p.tangents = tangents;
    p.texcoords = uv;
  }
  return glb.add_mesh(name, std::span<const GlbPrimitive>(&p, 1));
}

// The form base as the backing mesh, lowered by `depth` under the strokes standing on it.
int add_form_mesh(GlbBuilder& glb, FormMesh& mesh, float depth, int material) {
  for (glm::vec3& p : mesh.positions) p.z -= depth;
  std::vector<uint32_t> indices;
  indices.reserve(3 * mesh.triangles.size());
  for (const glm::uvec3& t : mesh.triangles) indices.insert(indices.end(), {t.x, t.y, t.z});
  const GlbPrimitive p{mesh.positions, mesh.normals, {}, {}, {}, indices, material, {}};
  return glb.add_mesh("form", std::span<const GlbPrimitive>(&p, 1));
}

}  // namespace

ReliefGlbReport write_relief_glb(const std::filesystem::path& path, const Relief& relief,
                                 const MaterialPreset& material, const ReliefMaps* maps,
                                 const ReliefGlbParams& params, glm::vec3 canvas_color) {
  Stopwatch clock;
  GlbBuilder glb;
  const int paint = style_material(glb, "paint", material);
  GlbMaterial canvas;
  canvas.name = "canvas";
  canvas.base_color = glm::vec4(canvas_color, 1.0f);
  canvas.roughness = 1.0f;
  const int canvas_material = glb.add_material(canvas);

  std::vector<int> children;
  std::vector<GlbPrimitive> parts;
  std::vector<uint32_t> groups;
  for (const StrokeMesh& mesh : relief.meshes)
    if (!mesh.triangles.empty()) {
      parts.push_back(stroke_primitive(mesh, paint));
      groups.push_back(mesh.group);
    }
  // The PNGs first, so that the binary buffer is allocated once at its final size.
  std::vector<uint8_t> albedo_png, normal_png;
  if (maps) {
    albedo_png = encode_png(maps->albedo);
    normal_png = encode_png(maps->normal);
  }
  ReliefGlbReport report;
  FormMesh form;
  if (!relief.base.empty()) {
    form = form_mesh(relief.base, relief.aspect, params.form_mesh);
    report.form_vertices = form.positions.size();
    report.form_triangles = form.triangles.size();
    report.form_error = form.max_error;
  }
  size_t bytes = albedo_png.size() + normal_png.size() + 4096;  // + the two planes and paddings
  bytes += form.positions.size() * 2 * sizeof(glm::vec3) + form.triangles.size() * sizeof(glm::uvec3);
  if (params.split_groups)
    for (const GlbPrimitive& p : parts) bytes += GlbBuilder::primitive_bytes(p);
  glb.reserve(bytes);
  if (params.split_groups) {
    for (size_t i = 0; i < parts.size(); ++i) {
      const std::string name = "group_" + std::to_string(groups[i]);
      children.push_back(glb.add_node(name, glb.add_mesh(name, std::span<const GlbPrimitive>(&parts[i], 1))));
    }
  } else if (!parts.empty()) {
    // The joined strokes are as large as the file: read from the meshes as it is written, not copied.
    children.push_back(glb.add_node("strokes", glb.add_merged_mesh("strokes", parts, GlbArrays::referenced)));
  }
  if (relief.base.empty()) {
    children.push_back(glb.add_node(
        "canvas", add_plane(glb, "canvas", relief.aspect, -params.canvas_depth, canvas_material, false)));
  } else {
    children.push_back(glb.add_node("form", add_form_mesh(glb, form, params.canvas_depth, canvas_material)));
  }
  if (maps) {
    const int albedo = glb.add_png_texture(albedo_png, "albedo");
    const int normal = glb.add_png_texture(normal_png, "normal");
    const int textured = style_material(glb, "relief_maps", material, albedo, normal);
    children.push_back(glb.add_node("relief_maps",
                                    add_plane(glb, "relief_maps", relief.aspect, 0.0f, textured, true),
                                    glm::vec3(params.maps_offset, 0.0f, 0.0f)));
  }
  glb.add_root(glb.add_node("relief", -1, glm::vec3(-0.5f, -0.5f * relief.aspect, 0.0f), children));

  static_cast<GlbReport&>(report) = glb.counts();
  report.bytes = glb.write(path);
  report.ms = clock.elapsed_ms();
  return report;
}

GlbReport write_solid_glb(const std::filesystem::path& path, const SolidMesh& solid,
                          const MaterialPreset& material) {
  Stopwatch clock;
  GlbBuilder glb;
  const int m = style_material(glb, "solid", material);
  std::vector<uint32_t> indices;
  indices.reserve(solid.triangles.size() * 3);
  for (const glm::uvec3& t : solid.triangles) indices.insert(indices.end(), {t.x, t.y, t.z});
  const GlbPrimitive p{solid.positions, {}, {}, {}, {}, indices, m, {}};
  glb.add_root(
      glb.add_node("relief_solid", glb.add_mesh("relief_solid", std::span<const GlbPrimitive>(&p, 1))));
  GlbReport report = glb.counts();
  report.bytes = glb.write(path);
  report.ms = clock.elapsed_ms();
  return report;
}

}  // namespace relievo
