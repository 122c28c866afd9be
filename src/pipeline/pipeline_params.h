// PipelineParams: the parameters of the stage chain — style, seed, canvas, strokes, relief meshes,
// composition, baking and the style's material — each held once. The stage structs inside keep fields
// that the pipeline fills from their one source here (StrokeParams::seed and SamplerParams::seed from
// `seed`, ReliefParams::style from `style`, InflateParams::shape from OutlineParams::shape): what a caller
// writes into those copies is ignored. stroke_stage_params / relief_stage_params / planar_stage_params
// hand each stage its struct with them filled in.
#pragma once

#include <cstdint>

#include "canvas/render_canvas.h"
#include "compose/bake.h"
#include "compose/compose.h"
#include "form/form_base.h"
#include "relief/build_meshes.h"
#include "relief/style.h"
#include "render/material.h"
#include "strokes/make_strokes.h"
#include "strokes/planar_render.h"

namespace relievo {

struct PipelineParams {
  Style style = Style::oil;  ///< the style preset (relief height ratio; material picked by style_preset)
  uint64_t seed = 1;         ///< every random choice of the run: sampler, planar render
  CanvasParams canvas;       ///< size, camera framing (yaw/pitch), canvas shading
  /// The bas-relief base under the strokes: none here, as for the default style (oil); the presets take
  /// form_defaults of their style (clay, bronze and stone stand on a base).
  FormParams form = form_defaults("oil");
  StrokeParams strokes;      ///< sampler, shaping, merging (their seeds come from `seed`)
  ReliefParams relief;       ///< outline, spine, inflate, smooth (style from `style`; the inflation's
                             ///< footprint shape from relief.outline.shape)
  ComposeParams compose;     ///< its canvas_color is also relief.glb's backing plane
  BakeParams bake;
  MaterialPreset material;  ///< styles the stroke colours (albedo stage), shading of previews and viewer
};

/// The stroke stage's parameters: params.strokes with the seed of `params`.
StrokeParams stroke_stage_params(const PipelineParams& params);

/// The relief stage's parameters: params.relief with the style of `params` and the inflation's footprint
/// shape equal to the outline's.
ReliefParams relief_stage_params(const PipelineParams& params);

/// A planar render's parameters: `planar` with the seed of `params`.
PlanarParams planar_stage_params(const PipelineParams& params, PlanarParams planar);

}  // namespace relievo
