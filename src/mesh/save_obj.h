// save_obj: writes a painted mesh with its appearance as OBJ + MTL (internal to src/mesh, used by
// save_mesh), so a textured model keeps its texture once painted.
#pragma once

#include <filesystem>
#include <string>

#include "mesh/mesh.h"

namespace relievo {

/// The OBJ text of a mesh: `v x y z r g b` (colours as linear floats, what load_mesh reads back),
/// texture-coordinate set 0 as `vt` (deduplicated, v flipped to OBJ's bottom-left origin), faces
/// `f v/vt` grouped by `usemtl` runs, and `mtllib mtl_name` when the mesh has materials.
std::string encode_obj(const Mesh& mesh, const std::string& mtl_name);

/// The MTL text of the mesh's materials: Kd from the colour factor, map_Kd the texture's source path
/// relative to `folder` (where the .mtl goes). Unnamed materials are called material_N.
std::string encode_mtl(const Mesh& mesh, const std::filesystem::path& folder);

/// Writes path (.obj) and, when the mesh has materials, the .mtl beside it (same stem), atomically each.
void save_obj(const std::filesystem::path& path, const Mesh& mesh);

}  // namespace relievo
