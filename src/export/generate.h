// generate: the whole job of `relievo generate` — load the painted model, render the canvas, make and
// merge the strokes, mesh the groups, compose the relief, bake its maps, render the relit preview (and a
// turntable), the outline and the planar strokes, export the glTF files — and write everything with
// report.json into one folder. Every file is written atomically: a file with a final name is complete.
//
// Files (in `folder`): height.png (16-bit), normal.png, albedo.png, preview.png [preview_000.png …],
// strokes.png, outline.png, relief.glb, outline.glb [relief_solid.glb], report.json (written last).
//
// report.json: {"version", "model", "style", "seed",
//   "load": mesh load_report_json (format, faces, polygons_concave, warnings, ...),
//   "counts": {"model_vertices", "model_faces", "seeds", "strokes", "groups", "meshed", "meshes",
//              "skipped": {reason: count}, "skipped_total", "vertices", "triangles", "painted_pixels"},
//   "height": {"mean", "max"}          — the baked 16-bit field over painted pixels, relief units
//   "maps": {"width", "height", "height_scale", "pixel_size"} — 65535 in height.png = height_scale
//   "preview": {"light_position", "shadowed_pixels", "turntable"},
//   "relief_glb": {"nodes", "vertices", "triangles", "bytes"}, ["solid": {"vertices", "triangles",
//   "volume_mm3", "closed", "bytes"}],
//   "ms": {"load", "canvas", "strokes", "meshes", "compose", "bake", "preview", "write_maps", "join" — the
//          main lane — and "outline", "outline_glb", "strokes_render", "relief_glb", ["solid_glb"] — side
//          lanes that overlap it — and "total" (wall)}, "peak_memory_mib" (core peak_memory_mib),
//   "parameters": params_to_json(params), "files": [names]}
// Only "ms" and "peak_memory_mib" vary between runs with the same input and parameters; every other byte
// of every file is determined by them.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "export/generate_params.h"

namespace relievo {

struct GenerateOptions {
  bool quiet = false;  ///< no progress line (it shows only on a terminal anyway) and no warnings
};

struct GenerateResult {
  nlohmann::json report;                     ///< what report.json holds
  std::vector<std::filesystem::path> files;  ///< every file written, in writing order (report.json last)
};

/// Runs the job. Creates `folder` when missing.
/// @throws InputError for a bad model or parameters, GeometryError / IoError for failures on the way.
GenerateResult generate(const std::filesystem::path& model, const std::filesystem::path& folder,
                        const GenerateParams& params, const GenerateOptions& options = {});

/// The version string written into reports.
std::string relievo_version();

}  // namespace relievo
