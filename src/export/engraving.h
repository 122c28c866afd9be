// write_engraving: the products of an engraved relief — ridge meshes standing on a plate, e.g. a line
// drawing's ink raised by lineart/ridges.h — into a folder: the ridges laid on the plate (compose, heights
// combined by max, no piling), its relief maps and relit preview, relief.glb (the ridges over the plate,
// which spans the drawing's frame) and, when asked, the watertight print solid.
//
// Files (in `folder`): height.png (16-bit; 65535 = report "maps.height_scale" canvas widths), normal.png,
// preview.png, relief.glb [relief_solid.glb].
// The report: {"height": {"max", "mean"} — the composed field over the ridges, canvas widths —,
//   "maps": {"width", "height", "height_scale", "pixel_size"}, "preview": {"light_position",
//   "shadowed_pixels"}, "relief_glb": {"vertices", "triangles", "bytes"},
//   ["solid": {"vertices", "triangles", "cells", "volume_mm3", "closed", "bytes"}]}.
#pragma once

#include <filesystem>
#include <glm/glm.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "compose/compose.h"
#include "export/solid.h"
#include "pipeline/stage_timer.h"
#include "relief/stroke_mesh.h"
#include "render/material.h"

namespace relievo {

struct EngravingParams {
  MaterialPreset material = material_preset(Style::bronze);  ///< of the ridges and the plate alike
  glm::vec3 light_offset{-0.8f, 0.6f, 0.6f};  ///< preview light from the plate's centre, canvas widths
  bool solid = false;                         ///< also write relief_solid.glb
  /// The print solid's size; its grid follows the height field up to 2048 cells across, so lines a few
  /// pixels wide keep their shape.
  SolidParams solid_params{.max_cells = 2048};
};

struct EngravingFiles {
  nlohmann::json report;           ///< see above
  std::vector<std::string> names;  ///< the files written, in writing order
};

/// Writes the engraving of `ridges` (relief space, boundary at z = 0) on a canvas of `canvas` pixels.
/// The plate takes the material's tint. Stages are timed in `timer` as "engrave_compose",
/// "engrave_bake", "engrave_preview", "engrave_maps", "relief_glb" and "solid_glb".
/// @throws InputError for an empty canvas or inconsistent meshes, IoError when writing fails.
EngravingFiles write_engraving(const std::filesystem::path& folder, std::vector<StrokeMesh>&& ridges,
                               CanvasSize canvas, const EngravingParams& params, StageTimer& timer);

}  // namespace relievo
