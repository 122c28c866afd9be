// render_penink: the pen-and-ink family (Winkenbach & Salesin 1996): controlled-density hatching of a
// parameterised surface (§3.1) in the canvas's view, the stroke textures of §4.2 (stippling,
// crosshatching, wood planks), indication from the red channel, and the layers a drawing is made of —
// per object `texture`, `filler`, `shadow` and `outline` — as one vector Drawing (svg_writer.h,
// polygon_raster.h).
//
// Plug-ins: the outline strokes (planar-map edges o1–o4, §3.3.1) and the shadow mask (§3.4) come from
// outside as plain data (PeninkPlugins); without them those groups stay empty.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "canvas/render_canvas.h"
#include "core/image.h"
#include "mesh/mesh.h"
#include "penink/domain.h"
#include "penink/ink.h"
#include "penink/line_layout.h"
#include "penink/tone.h"
#include "penink/trace.h"
#include "pipeline/stage_timer.h"
#include "vector/drawing.h"

namespace relievo {

/// Which parameter-domain directions the strokes run along.
enum class HatchDirections {
  u,          ///< along u (the lines v = const)
  v,          ///< along v (u = const)
  uv,         ///< both, each carrying 1 − sqrt(1 − T) so that the crossed coverage is T
  principal,  ///< per chart the constant uv direction closest to the canvas principal_direction field
};

/// The stroke texture.
enum class PeninkTexture {
  hatch,       ///< controlled-density hatching
  crosshatch,  ///< hatching, and a second, perpendicular direction for tones above crosshatch_from
  stipple,     ///< stipples along the hatching paths
  planks,      ///< wood: board gaps as long, thick strokes, grain as thin broken wavy strokes between
};

struct PeninkParams {
  HatchDirections directions = HatchDirections::u;
  PeninkTexture texture = PeninkTexture::hatch;
  ToneParams tone;
  float thickness_max = 1.5f;  ///< θ̄, pixels
  LayoutParams layout;         ///< σ and the stepping; its spacing is set to θ̄ / T̄ per pass
  InkStyle ink;
  TraceParams trace;
  StippleStyle stipple;
  float crosshatch_from = 0.5f;  ///< crosshatch: the first direction carries the tone up to this, [0, 1)
  bool indication = false;       ///< draw texture in full only where the red channel (canvas detail) is
                                 ///< high: a stroke is kept where detail / indication_full exceeds its
                                 ///< own random threshold, so texture fades out towards red 0
  float indication_full = 0.5f;  ///< detail at and above which the texture is drawn in full, (0, 1]
  int planks = 8;                ///< planks: boards across each chart
  float plank_gap = 1.3f;        ///< planks: gap stroke thickness, times θ̄
  float shadow_tone = 0.35f;     ///< the tone shadow strokes add where the shadow mask is set, [0, 1]
};

/// What comes from the outline and shadow builders.
struct PeninkPlugins {
  std::vector<std::vector<StrokePath>> outlines;  ///< per object index: outline strokes, pixels
  const Image<uint8_t>* shadow = nullptr;         ///< canvas-sized, 1 where the surface is in shadow
};

/// Counts of one layer.
struct LayerCounts {
  size_t strokes = 0;      ///< stroke paths (stipples: dots)
  size_t polygons = 0;     ///< ink polygons written
  double ink_length = 0.0; ///< centreline length, pixels (stipples: 0)
};

struct PeninkReport {
  std::map<std::string, LayerCounts> layers;  ///< "texture", "filler", "shadow", "outline"
  size_t lines = 0;          ///< hatching lines laid out (all levels, all passes)
  size_t paths = 0;          ///< visible stroke paths traced
  size_t path_vertices = 0;  ///< their vertices
  std::vector<float> tone_max;  ///< T̄ of each pass
  std::vector<float> spacing;   ///< d̄′ of each pass, pixels
};

/// A traced stroke of one pass, before it becomes ink (kept for tests and diagnostics).
struct TracedStroke {
  HatchLine line;
  size_t pass = 0;
  std::vector<InkSample> samples;  ///< thickness per vertex (0 where nothing is drawn)
  uint32_t object = 0;
};

struct PeninkResult {
  Drawing drawing;
  std::vector<StrokePath> plotter_strokes;  ///< every black stroke (stipples as short strokes), pixels
  std::vector<TracedStroke> traced;         ///< every traced stroke of every pass
  PeninkReport report;
};

/// The pen-and-ink drawing of `mesh` as `canvas` sees it.
/// @pre canvas.canvas has surface layers (CanvasParams::surface_layers); with directions principal, its
///      principal_direction layer.
/// @throws InputError when a precondition fails or the domain does not fit the mesh.
PeninkResult render_penink(const Mesh& mesh, const CanvasResult& canvas, const SurfaceDomain& domain,
                           const PeninkParams& params, const PeninkPlugins& plugins, uint64_t seed,
                           StageTimer* timer = nullptr);

/// Checks the ranges of params. @throws InputError naming the field.
void validate(const PeninkParams& params);

}  // namespace relievo
