// load_mesh: reads a painted mesh from OBJ, PLY, OFF/COFF, STL or glTF/GLB (JSON through tinygltf).
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "core/progress.h"
#include "mesh/mesh.h"

namespace relievo {

/// What a load found in the file.
struct LoadReport {
  std::string format;                 ///< "obj", "ply", "off", "stl", "gltf", "glb"
  size_t vertices = 0;                ///< vertices in the result
  size_t faces = 0;                   ///< triangles in the result
  size_t polygons_triangulated = 0;   ///< faces with more than three corners that were split
  size_t polygons_concave = 0;        ///< of those, the concave ones (split by ear clipping)
  size_t polygons_not_simple = 0;     ///< of those, the ones with crossing edges or no area (fans; warned)
  size_t faces_dropped = 0;           ///< zero-area (degenerate) triangles removed
  bool had_colors = false;            ///< the file carried vertex colours (else detail 0.5 everywhere)
  bool had_normals = false;           ///< the file carried vertex normals (else computed, angle-weighted)
  size_t vertices_removed = 0;        ///< vertices no kept face refers to, removed
  uint32_t objects = 1;               ///< scene objects (glTF node/mesh instances; 1 for other formats)
  size_t materials = 0;               ///< materials read (glTF materials, OBJ newmtl, PLY TextureFile)
  size_t textures = 0;                ///< base-colour images decoded (failed ones are warnings instead)
  std::vector<std::string> warnings;  ///< non-fatal problems the reader reported, one line each
};

struct LoadedMesh {
  Mesh mesh;
  LoadReport report;
};

/// Loads a mesh; colours become linear RGBA in [0, 1] (grey 0.5 with red 0.5 when absent), normals are
/// computed when absent, polygons are triangulated, zero-area faces dropped and counted.
/// The format follows the extension (case-insensitive): .obj (`v x y z [r g b]`, `vn`, `vt`, polygons
/// with v, v/vt, v//vn, v/vt/vn and negative corners), .ply (ASCII
/// and binary), .off (OFF/COFF/NOFF/CNOFF), .stl (ASCII and binary; vertices welded), .gltf/.glb (every
/// triangle primitive of the default scene, node transforms applied, one object per node instance).
/// 8-bit colours (PLY, COFF, OBJ written as 0..255) are taken as stored value / 255 without an sRGB
/// decode: painted detail is authored as a plain number, so the stored number is what the painter meant.
/// Polygons are split as fans from their first corner when convex and by ear clipping when concave
/// (see triangulate_polygon); self-intersecting ones are fanned with a warning.
///
/// Limits (hostile files are refused, not obeyed): the model and every resource it names must be regular
/// files (FIFOs, sockets, devices and folders are refused without blocking); glTF buffer and image URIs
/// must be data URIs or relative paths inside the model's folder (no "..", no absolute paths, no
/// schemes); the finished mesh has at most 50,000,000 vertices and 50,000,000 triangles (counted before
/// anything is allocated for them, glTF instances and split polygons included); a polygon has at most
/// 65,536 corners, and a non-convex one at most 4,096 (kMaxSplitCorners); a glTF scene is walked through
/// at most 1,000,000 node instances; glTF JSON nests at most 256 levels deep; every count in a file is
/// checked against the bytes that hold it. Bytes of the file quoted in a message are escaped (printable).
/// @throws InputError naming the file and the reason: missing, empty, truncated or garbled file, unknown
///         extension, NaN/Inf coordinates, out-of-range face indices, no faces (or only degenerate ones),
///         a non-regular file, a limit above exceeded.
LoadedMesh load_mesh(const std::filesystem::path& path);

/// The one-line warning a command prints when a model has no vertex colours (report.had_colors false).
std::string missing_colors_warning(const std::filesystem::path& path);

/// load_mesh, then every warning about the result printed through `verbosity` (core/progress.h): the
/// missing vertex colours and each of the loader's warnings (e.g. a texture that could not be read), each
/// naming the file.
LoadedMesh load_mesh_warning(const std::filesystem::path& path, const Verbosity& verbosity);

/// The report as the "load" object of the commands' report.json: format, vertices, faces, had_colors,
/// had_normals, polygons_triangulated, polygons_concave, polygons_not_simple, faces_dropped,
/// vertices_removed, objects, materials, textures and warnings.
nlohmann::json load_report_json(const LoadReport& report);

}  // namespace relievo
