// PipelineParams: the parameters of the stage chain — style, seed, canvas, strokes, relief meshes,
// composition, baking and the style's material — each held once. The seed and the style are not part of
// any stage's struct: the pipeline passes them to the stages that use them (the sampler, the planar
// render, the relief meshes' height ratio).
#pragma once

#include <cstdint>

#include "canvas/render_canvas.h"
#include "compose/bake.h"
#include "compose/compose.h"
#include "form/form_base.h"
#include "palette/apply_palette.h"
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
  StrokeParams strokes;      ///< sampler, shaping, merging
  PaletteParams palette;     ///< colour chart and mood the stroke colours are mapped onto (none by default)
  ReliefParams relief;       ///< outline, spine, inflate, smooth
  ComposeParams compose;     ///< its canvas_color is also relief.glb's backing plane
  BakeParams bake;
  MaterialPreset material;  ///< styles the stroke colours (albedo stage), shading of previews and viewer
};

}  // namespace relievo
