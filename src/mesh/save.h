// save_mesh: writes a painted mesh as binary PLY, GLB or OBJ, atomically (no half-written file ever carries
// the final name).
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "mesh/mesh.h"

namespace relievo {

/// Writes @p mesh to @p path; the format follows the extension (case-insensitive):
/// - .ply: binary little-endian PLY; vertex x y z nx ny nz (float) red green blue alpha (uchar, colour
///   × 255 rounded), face vertex_indices (uchar count, uint indices) and, when the mesh has more than one
///   object, a face property `uint object` (load_mesh reads it back into face_objects).
/// - .glb: glTF 2.0 binary; one node and mesh per object, POSITION (with min/max), NORMAL, COLOR_0 as float
///   VEC4 and uint32 indices.
/// - .obj: OBJ with `v x y z r g b`, the texture coordinates and materials, and its .mtl beside it
///   (save_obj.h): the format that keeps a textured model's appearance.
/// Missing normals are computed (angle-weighted) and missing colours written as grey 0.5.
/// @throws InputError for an unknown extension, GeometryError when the attribute counts do not match the
///         vertex count or an index is out of range, IoError when writing fails.
void save_mesh(const std::filesystem::path& path, const Mesh& mesh);

/// The bytes save_mesh writes for a .ply / .glb file (deterministic: the same mesh gives the same bytes).
std::vector<uint8_t> encode_ply(const Mesh& mesh);
std::vector<uint8_t> encode_glb(const Mesh& mesh);

}  // namespace relievo
