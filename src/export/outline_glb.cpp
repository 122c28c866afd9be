#include "export/outline_glb.h"

#include <vector>

#include "core/report.h"
#include "render/outline_normals.h"

namespace relievo {

GlbReport write_outline_glb(const std::filesystem::path& path, const Mesh& mesh,
                            const OutlineGlbParams& params) {
  Stopwatch clock;
  HullParams hull_params = params.hull;
  hull_params.constant_width = false;
  const Mesh hull = inverted_hull(mesh, hull_params);  // validates the mesh

  // Unit normals for the model: its own where usable, else the outline normals.
  const std::vector<glm::vec3> fallback = outline_normals(mesh).normals;
  std::vector<glm::vec3> normals(mesh.positions.size());
  for (size_t i = 0; i < normals.size(); ++i) {
    const glm::vec3 n = i < mesh.normals.size() ? mesh.normals[i] : glm::vec3(0.0f);
    const float length = glm::length(n);
    normals[i] = length > 0.5f && length < 2.0f ? n / length : fallback[i];
  }
  std::vector<glm::vec3> colors;
  if (params.vertex_colors && mesh.colors.size() == mesh.positions.size())
    for (const glm::vec4& c : mesh.colors) colors.push_back(glm::vec3(c));
  const auto flatten = [](const std::vector<glm::uvec3>& triangles) {
    std::vector<uint32_t> indices;
    indices.reserve(triangles.size() * 3);
    for (const glm::uvec3& t : triangles) indices.insert(indices.end(), {t.x, t.y, t.z});
    return indices;
  };
  const std::vector<uint32_t> model_indices = flatten(mesh.triangles), hull_indices = flatten(hull.triangles);

  GlbBuilder glb;
  GlbMaterial surface;
  surface.name = "surface";
  surface.base_color = glm::vec4(params.surface_color, 1.0f);
  surface.roughness = 0.8f;
  GlbMaterial outline;
  outline.name = "outline";
  outline.base_color = glm::vec4(params.outline_color, 1.0f);
  outline.unlit = true;
  const int surface_material = glb.add_material(surface), outline_material = glb.add_material(outline);

  const GlbPrimitive model{mesh.positions, normals, {}, colors, {}, model_indices, surface_material, {}};
  const GlbPrimitive shell{hull.positions, {}, {}, {}, {}, hull_indices, outline_material, {}};
  const int children[2] = {
      glb.add_node("model", glb.add_mesh("model", std::span<const GlbPrimitive>(&model, 1))),
      glb.add_node("outline", glb.add_mesh("outline", std::span<const GlbPrimitive>(&shell, 1)))};
  glb.add_root(glb.add_node("outlined_model", -1, glm::vec3(0.0f), children));

  GlbReport report = glb.counts();
  report.bytes = glb.write(path);
  report.ms = clock.elapsed_ms();
  return report;
}

}  // namespace relievo
