// load_mesh: reads a painted mesh from OBJ, PLY, OFF/COFF, STL (OpenMesh) or glTF/GLB (tinygltf).
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

#include "mesh/mesh.h"

namespace relievo {

/// What a load found in the file.
struct LoadReport {
  std::string format;                 ///< "obj", "ply", "off", "stl", "gltf", "glb"
  size_t vertices = 0;                ///< vertices in the result
  size_t faces = 0;                   ///< triangles in the result
  size_t polygons_triangulated = 0;   ///< faces with more than three corners that were split
  size_t faces_dropped = 0;           ///< zero-area (degenerate) triangles removed
  bool had_colors = false;            ///< the file carried vertex colours (else detail 0.5 everywhere)
  bool had_normals = false;           ///< the file carried vertex normals (else computed, angle-weighted)
};

struct LoadedMesh {
  Mesh mesh;
  LoadReport report;
};

/// Loads a mesh; colours become linear RGBA in [0, 1] (grey 0.5 with red 0.5 when absent), normals are
/// computed when absent, polygons are triangulated, zero-area faces dropped and counted.
/// @throws InputError naming the file and the reason: missing, empty, truncated or garbled file, unknown
///         extension, NaN/Inf coordinates, out-of-range face indices, no faces.
LoadedMesh load_mesh(const std::filesystem::path& path);

}  // namespace relievo
