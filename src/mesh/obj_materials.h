// obj_materials: the appearance of an OBJ file (internal to src/mesh, used by load.cpp): its `mtllib`
// material libraries (Kd, map_Kd), the `usemtl` faces, and its `vt` coordinates turned to the top-left
// origin the Mesh uses.
#pragma once

#include <filesystem>
#include <string>

#include "mesh/polygon_soup.h"

namespace relievo {

/// Completes an OBJ soup from read_obj: flips v (OBJ's origin is the image's bottom-left), reads each
/// material library (relative to the OBJ's folder; inside it) and fills soup->materials (Kd as the
/// linear colour factor; map_Kd, relative to the .mtl's folder, as the base-colour texture, which the
/// MTL format multiplies by Kd) and soup->textures, and points face_materials at them. Map options
/// (-s, -o, -bm, -clamp, …) are skipped with a warning; a file name may contain spaces. A missing or
/// refused library, a material no library defines and a texture that cannot be used are warnings:
/// those faces fall back to their material's Kd, or to no material.
void read_obj_materials(const std::filesystem::path& folder, PolygonSoup* soup);

/// Completes a PLY soup from read_ply (MeshLab's convention): flips v, and when the header names a
/// `comment TextureFile NAME` (relative to the PLY's folder; inside it) makes one material with that
/// texture for every face. A texture that cannot be used is a warning, and the model gets no material.
void read_ply_materials(const std::filesystem::path& folder, PolygonSoup* soup);

}  // namespace relievo
