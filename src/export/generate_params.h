// GenerateParams: every parameter of the whole `relievo generate` job, the built-in style presets, and
// their JSON form (`relievo styles` prints the presets; `--config FILE` overrides any subset; report.json
// records every parameter used). One field list drives reading and writing, so the three never disagree.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <nlohmann/json.hpp>
#include <string>

#include "canvas/render_canvas.h"
#include "compose/bake.h"
#include "compose/compose.h"
#include "export/relief_glb.h"
#include "export/solid.h"
#include "form/form_base.h"
#include "relief/build_meshes.h"
#include "relief/style.h"
#include "render/material.h"
#include "render/outline_render.h"
#include "render/preview.h"
#include "strokes/make_strokes.h"
#include "strokes/planar_render.h"

namespace relievo {

struct GenerateParams {
  Style style = Style::oil;
  uint64_t seed = 1;     ///< every random choice of the run
  CanvasParams canvas;   ///< size, camera framing (yaw/pitch), canvas shading
  StrokeParams strokes;  ///< sampler, shaping, merging (seed comes from `seed`)
  FormParams form;       ///< the bas-relief base under the strokes (form_defaults of the style)
  ReliefParams relief;   ///< outline, spine, inflate, smooth (style from `style`)
  ComposeParams compose;
  BakeParams bake;
  MaterialPreset material;                    ///< preview, viewer and glTF material of the style
  glm::vec3 light_offset{-0.8f, 0.6f, 0.6f};  ///< preview light from the canvas centre, canvas widths
                                              ///< (--light); the relief presets raise it to z = 1.2
  PreviewParams preview;                      ///< its light is set from light_offset
  int turntable = 0;                          ///< extra previews with the light circling (--turntable N)
  OutlineRenderParams outline;                ///< outline.png; its hull widths also shape outline.glb
  PlanarParams planar;                        ///< strokes.png (its seed comes from `seed`)
  ReliefGlbParams relief_glb;                 ///< split_groups (--split-groups)
  bool maps = false;                          ///< relief.glb gets the textured maps plane (--maps)
  bool solid = false;                         ///< also write relief_solid.glb (--solid)
  SolidParams solid_params;                   ///< width_mm (--width-mm), base, scale, grid
};

/// The documented ranges of the form's depth (relief units) and compression (α), for --config and the
/// command lines.
inline constexpr float kFormDepthRange[2] = {0.0f, 0.5f};
inline constexpr float kFormCompressionRange[2] = {0.0f, 100.0f};

/// The built-in preset of a style: defaults everywhere, the style's material, seed 1.
GenerateParams style_preset(Style style);

/// Every parameter as JSON: {"style", "seed", "canvas": {...}, "strokes": {...}, "relief": {...},
/// "compose": {...}, "maps": {...}, "material": {...}, "preview": {...}, "outline": {...}, "planar": {...},
/// "export": {...}, "form": {"mode": "none"|"depth", "depth", "compression", "step_threshold",
/// "unsharp_amount", "unsharp_radius", "tolerance", "max_iterations"}}.
nlohmann::json params_to_json(const GenerateParams& params);

/// Overrides the parameters present in `json` (same layout as params_to_json; any subset; "style" is
/// ignored here — pick the preset first with config_style). Strict: unknown keys, wrong types,
/// out-of-range enum names and form values outside their ranges (kFormDepthRange, kFormCompressionRange,
/// FormParams' own bounds) are errors.
/// @param source  names the input in errors (the config file)
/// @throws InputError "<source>: <key path>: <reason>"
void apply_params_json(const nlohmann::json& json, const std::string& source, GenerateParams* params);

/// The style a config names ("style": "clay"), if any. @throws InputError for a bad name or type.
bool config_style(const nlohmann::json& json, const std::string& source, Style* style);

/// {"oil": params_to_json(style_preset(oil)), "clay": ..., "bronze": ..., "stone": ...}
nlohmann::json builtin_presets();

}  // namespace relievo
