// GenerateParams: every parameter of the whole `relievo generate` job, the built-in style presets, and
// their JSON form (`relievo styles` prints the presets; `--config FILE` overrides any subset; report.json
// records every parameter used). One field list drives reading and writing, so the three never disagree.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "canvas/render_canvas.h"
#include "compose/bake.h"
#include "compose/compose.h"
#include "export/relief_glb.h"
#include "export/solid.h"
#include "pipeline/pipeline_params.h"
#include "relief/build_meshes.h"
#include "relief/style.h"
#include "render/material.h"
#include "render/outline_render.h"
#include "render/preview.h"
#include "strokes/make_strokes.h"
#include "strokes/planar_render.h"

namespace relievo {

/// The stage chain's parameters (style, seed, canvas … material: pipeline/pipeline_params.h, each held
/// once) and what generate does with its products: previews, outline, planar render, glTF files.
struct GenerateParams : PipelineParams {
  glm::vec3 light_offset{-0.8f, 0.6f, 0.6f};  ///< preview light from the canvas centre, canvas widths
                                              ///< (--light); the relief presets raise it to z = 1.2
  PreviewParams preview;                      ///< its light is set from light_offset
  int turntable = 0;                          ///< extra previews with the light circling (--turntable N)
  OutlineRenderParams outline;                ///< outline.png; its hull widths also shape outline.glb
  PlanarParams planar;                        ///< strokes.png (drawn with `seed`)
  ReliefGlbParams relief_glb;  ///< split_groups (--split-groups); the backing plane is compose.canvas_color
  bool maps = false;           ///< relief.glb gets the textured maps plane (--maps)
  bool solid = false;          ///< also write relief_solid.glb (--solid)
  SolidParams solid_params;    ///< width_mm (--width-mm), base, scale, grid
};

/// The built-in preset of a style: defaults everywhere, the style's material, seed 1.
GenerateParams style_preset(Style style);

/// Every parameter as JSON: {"style", "seed", "canvas": {...}, "strokes": {...}, "relief": {...},
/// "compose": {...}, "maps": {...}, "material": {...}, "preview": {...}, "outline": {...}, "planar": {...},
/// "form": {"mode": "none"|"depth", "depth", "compression", ...}, "palette": {"chart": "" | keyword | file,
/// "blend", "mood": {"energetic", "warm", "soft"}}, "export": {...}}.
nlohmann::json params_to_json(const GenerateParams& params);

/// Overrides the parameters present in `json` (same layout as params_to_json; any subset; "style" is
/// ignored here — pick the preset first with config_style). Strict: unknown keys, wrong types,
/// out-of-range enum names and numbers outside their documented range (parameter_ranges) are errors.
/// @param source  names the input in errors (the config file)
/// @throws InputError "<source>: <key path>: <reason>"
void apply_params_json(const nlohmann::json& json, const std::string& source, GenerateParams* params);

/// The style a config names ("style": "clay"), if any. @throws InputError for a bad name or type.
bool config_style(const nlohmann::json& json, const std::string& source, Style* style);

/// Checks every parameter against its documented range (parameter_ranges) and the cross-field rules
/// (r_min <= r_max <= 64 r_min, size_min <= size_max, a non-zero outline light direction).
/// @param source  names the parameters in errors
/// @throws InputError "<source>: <key path>: <value> is outside [lo, hi]" (or the rule broken)
void check_params(const GenerateParams& params, const std::string& source);

/// The documented range of every numeric parameter, in the layout of params_to_json: {"canvas": {"size":
/// [16, 8192], ...}, ...} (`relievo styles --ranges`). Parameters without an entry take any value of their
/// type (seed: any non-negative integer; booleans and names).
nlohmann::json parameter_ranges();

/// The names of an enumerated parameter, for command-line validators: {name, value} pairs.
std::vector<std::pair<std::string, DirectionSource>> direction_choices();
std::vector<std::pair<std::string, Profile>> profile_choices();
std::vector<std::pair<std::string, AlbedoSource>> albedo_choices();
std::vector<std::pair<std::string, FormMode>> form_mode_choices();

/// The documented ranges of the form's depth (relief units: canvas widths) and compression (α), shared
/// by --config and the command-line options.
inline constexpr double kFormDepthRange[2] = {0.0, 0.5};
inline constexpr double kFormCompressionRange[2] = {0.0, 100.0};
/// The documented range of the palette's blend (share of the sampled colour kept), shared likewise.
inline constexpr double kPaletteBlendRange[2] = {0.0, 1.0};

/// {"oil": params_to_json(style_preset(oil)), "clay": ..., "bronze": ..., "stone": ...}
nlohmann::json builtin_presets();

}  // namespace relievo
