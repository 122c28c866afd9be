// generate: the whole job of `relievo generate` — load the painted model, render the canvas, make and
// merge the strokes, mesh the groups, compose the relief, bake its maps, render the relit preview (and a
// turntable), the outline and the planar strokes, export the glTF files — and write everything with
// report.json into one folder. The stages are run_pipeline's (pipeline/pipeline.h). All or nothing: the
// products are written into a hidden sibling of the folder and published together at the end
// (pipeline/staged_folder.h), so a job that fails leaves none of its files behind.
//
// Files (in `folder`): height.png (16-bit), normal.png, albedo.png, preview.png [preview_000.png …],
// strokes.png, outline.png, relief.glb, outline.glb [relief_solid.glb], report.json (written last).
//
// report.json: {"version", "model", "style", "seed",
//   "load": mesh load_report_json (format, faces, polygons_concave, warnings, ...),
//   "counts": {"model_vertices", "model_faces", "seeds", "strokes", "groups", "meshed", "meshes",
//              "skipped": {reason: count}, "skipped_total", "vertices", "triangles", "painted_pixels"},
//   "height": {"mean", "max" — the baked 16-bit field over painted pixels, relief units —
//              "form": {"max"}, "strokes": {"mean", "max"}, "total": {"max"}} — the composed field: the
//              form base, the paint above it (over painted pixels), and both together, relief units
//   "form": {"mode": "none"} or {"mode": "depth", "depth", "max", "covered_pixels", "step_edges",
//            "clamped_pixels", "iterations", "residual", "converged", "agreement", "rank_correlation"}
//            — the base's solve and form_agreement of the baked heights against the canvas nearness
//   "maps": {"width", "height", "height_scale", "pixel_size"} — 65535 in height.png = height_scale
//   "preview": {"light_position", "shadowed_pixels", "turntable"},
//   ["palette": apply_palette.h's palette_report_json — the chart painted with (name, source, colours
//               after the mood), its uses, the mood and blend — only when a chart or mood was given],
//   "relief_glb": {"nodes", "vertices", "triangles", "form_vertices", "form_triangles", "form_error",
//                  "bytes"}, ["solid": {"vertices", "triangles",
//   "volume_mm3", "closed", "bytes"}],
//   "timings_ms": {"load", ["curvature"], "canvas", ["form"], "strokes", "meshes", "albedo", "compose", "bake",
//          ["agreement"], "preview", "write_maps", "join" — the main lane — and "outline", "outline_glb", "strokes_render",
//          "relief_glb", ["solid_glb"] — side lanes that overlap it — ["form_gradients", "form_dct",
//          "form_solve"] — parts of "form" — and "total" (wall)},
//   "peak_memory_mib" (core peak_memory_mib), "parameters": params_to_json(params), "files": [names]}
// Only "timings_ms" and "peak_memory_mib" vary between runs with the same input and parameters; every other
// byte of every file is determined by them.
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
  std::vector<std::filesystem::path> files;  ///< every file published, folder / name (report.json last)
};

/// Runs the job. Creates `folder` when missing; files of other names already there are left alone.
/// @throws UsageError for an empty folder path; InputError for a bad model or parameters outside their
///         ranges (check_params); GeometryError / IoError for failures on the way (nothing is published).
GenerateResult generate(const std::filesystem::path& model, const std::filesystem::path& folder,
                        const GenerateParams& params, const GenerateOptions& options = {});

/// The version string written into reports.
std::string relievo_version();

}  // namespace relievo
