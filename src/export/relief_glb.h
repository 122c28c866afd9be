// write_relief_glb: the composed relief as glTF (relief.glb) — the placed stroke meshes (POSITION, NORMAL,
// COLOR_0, indices) with the style's PBR metallic-roughness material, a backing canvas plane — or, when
// the relief stands on a form base, the base itself as an adaptive mesh over the canvas (form_mesh.h;
// flat parts take few triangles) with the canvas material — optionally
// one node per group, and optionally a flat relief plane carrying the baked maps (normalTexture +
// baseColorTexture) for viewers too light for the meshes.
//
// Scene: relief space maps to glTF as is (x right, y up, z toward the viewer; canvas width = 1 m), the
// root node "relief" translated by (−0.5, −aspect / 2, 0) so the canvas is centred on the origin. The
// maps plane, when present, stands beside the canvas (+1.1 in x).
// write_solid_glb: the watertight print solid (export/solid.h) as glTF, in metres.
#pragma once

#include <filesystem>
#include <glm/glm.hpp>

#include "compose/bake.h"
#include "compose/compose.h"
#include "export/solid.h"
#include "form/form_mesh.h"
#include "mesh/glb_builder.h"
#include "render/material.h"

namespace relievo {

struct ReliefGlbParams {
  bool split_groups = false;   ///< one node per stroke group (else one merged mesh)
  float canvas_depth = 2e-4f;  ///< the plane (or the form base) lies this far below the strokes' bases
                               ///< (relief units), so they do not fight it for depth
  float maps_offset = 1.1f;    ///< x offset of the maps plane from the canvas, relief units
  FormMeshParams form_mesh;    ///< the base mesh's height tolerance and root cell size
};

struct ReliefGlbReport : GlbReport {
  size_t form_vertices = 0;   ///< of the base mesh (0 without a base)
  size_t form_triangles = 0;  ///< of the base mesh
  float form_error = 0.0f;    ///< the base mesh's largest height deviation found while meshing, relief units
};

/// Writes relief.glb atomically. `maps` (optional) adds the textured relief plane; `canvas_color` (linear
/// RGB) is the backing plane's, the unpainted canvas of the composition (ComposeParams::canvas_color).
/// With a base (relief.base not empty) the backing is the base mesh in that colour, lowered by
/// canvas_depth as the plane is, and the report's form_* fields describe it.
/// @throws GeometryError for inconsistent meshes, IoError when writing fails.
ReliefGlbReport write_relief_glb(const std::filesystem::path& path, const Relief& relief,
                                 const MaterialPreset& material, const ReliefMaps* maps = nullptr,
                                 const ReliefGlbParams& params = {},
                                 glm::vec3 canvas_color = ComposeParams{}.canvas_color);

/// Writes the solid as one mesh (POSITION, indices) with the style's material. Throws IoError.
GlbReport write_solid_glb(const std::filesystem::path& path, const SolidMesh& solid,
                          const MaterialPreset& material);

}  // namespace relievo
