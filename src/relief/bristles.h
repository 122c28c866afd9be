// bristles: the marks a brush (or a painting knife) leaves in the paint of one stroke, evaluated at any
// point of its footprint: ridges along the stroke from a seeded set of bristles across its width (random
// spacing about a configured spacing, random loads), more paint at the start, bristles running dry one by
// one towards the tail, and faint streaks of the same bristles in the colour — the look of impasto in
// IMPaSTo and Corel Painter. A knife instead flattens the stroke's top and pushes the paint into sharp
// ridges along its edges.
#pragma once

#include <glm/glm.hpp>

#include "relief/footprint.h"

namespace relievo {

/// How a style's tool marks the paint. Lengths are fractions of the canvas width (relief units).
struct BrushMarks {
  bool enabled = false;            ///< false: the stroke keeps its smooth inflated surface
  float bristle_spacing = 0.004f;  ///< canvas widths between neighbouring bristle ridges, on average; > 0
  float spacing_jitter = 0.4f;     ///< [0, 1]: each bristle sits up to ± this × spacing / 2 off its lattice place
  float ridge_depth = 0.7f;        ///< [0, 1]: how deep the grooves between bristles cut, × the local height
  float load_jitter = 0.5f;        ///< [0, 1]: bristle loads spread over [1 − this, 1]
  float start_load = 0.25f;        ///< ≥ 0: the start carries 1 + this times the mean paint, the end less
  float tail = 0.25f;              ///< [0, 1]: the last fraction of the stroke over which bristles run dry
  float streaks = 0.08f;           ///< [0, 1]: ± fraction of the colour's brightness the bristles modulate
  float plateau = 0.0f;            ///< [0, 1], 0 = off (brush): caps the stroke at this × its crest (knife)
  float edge_ridge = 0.0f;         ///< ≥ 0: knife ridges along the edges, × the capped height
};

/// What the marks do at one point of a stroke.
struct BrushSample {
  float height = 0.0f;         ///< the stroke's own height there after the marks, relief units
  float color_scale = 1.0f;    ///< multiplies the stroke's colour (the bristle streaks)
  glm::vec2 tangent{1.0f, 0.0f};  ///< unit direction of the stroke's centre line nearest the point
};

/// The marks of `marks` on the stroke `footprint` (relief space) at relief point xy, where the smooth
/// inflated stroke stands `own_height` high and its mesh's crest is `crest`. `cell` is the size of the
/// field's pixels (relief units): ridges finer than two pixels fade out instead of aliasing.
/// Deterministic in the footprint's key.
BrushSample brush_sample(const BrushMarks& marks, const Footprint& footprint, glm::vec2 xy, float own_height,
                         float crest, float cell);

/// The ridge profile across a stroke alone: in [0, 1], 1 on a fully loaded bristle's crest, at signed
/// offset `across` (relief units) from the centre line, for a stroke of that key with `t` ∈ [0, 1] of
/// its length behind it (the tail dries). For tests and probes.
float bristle_profile(const BrushMarks& marks, uint32_t key, float across, float t);

/// @throws InputError when a field is out of range.
void validate_brush_marks(const BrushMarks& marks);

}  // namespace relievo
