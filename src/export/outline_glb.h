// write_outline_glb: the model with its inverted hull as real geometry (outline.glb): the model itself
// (its normals, a plain PBR material of the surface colour) and the hull — extruded by lerp(t_min, t_max,
// red) along the outline normals, winding flipped, unlit black through KHR_materials_unlit — so the
// outline shows in any single-sided glTF viewer without a custom shader.
#pragma once

#include <filesystem>
#include <glm/glm.hpp>

#include "mesh/glb_builder.h"
#include "mesh/mesh.h"
#include "render/inverted_hull.h"

namespace relievo {

struct OutlineGlbParams {
  HullParams hull;                             ///< widths (constant_width is ignored: no camera in a file)
  glm::vec3 surface_color{0.9f, 0.9f, 0.88f};  ///< linear baseColorFactor of the model
  glm::vec3 outline_color{0.0f};               ///< linear colour of the unlit hull
  bool vertex_colors = false;                  ///< also export the model's vertex colours as COLOR_0
};

/// @throws InputError for an empty mesh, GeometryError / IoError from the writer.
GlbReport write_outline_glb(const std::filesystem::path& path, const Mesh& mesh,
                            const OutlineGlbParams& params = {});

}  // namespace relievo
