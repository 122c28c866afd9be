// make_strokes: the stroke stage in one call — Poisson seeds from the canvas detail, strokes shaped from
// the canvas, strokes merged into groups. Later stages and `relievo generate` start here.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "canvas/canvas.h"
#include "strokes/merge_strokes.h"
#include "strokes/poisson_sampler.h"
#include "strokes/shape_strokes.h"
#include "strokes/stroke.h"
#include "strokes/stroke_colors.h"

namespace relievo {

struct StrokeParams {
  SamplerParams sampler;
  ShapeParams shape;
  MergeParams merge;
  StrokeColorParams colors;  ///< per-stroke colour jitter and its drift along a group
  int depth_layers = 6;      ///< depth bins of the painter's order (see assign_depth_layers); 1 = weight only
};

struct StrokeReport {
  size_t seeds = 0;
  size_t strokes = 0;
  size_t groups = 0;
  size_t singletons = 0;        ///< groups of one stroke
  size_t largest_group = 0;
  size_t restarts = 0;          ///< sampler fronts
  size_t fallback_directions = 0;
  double ms_sample = 0.0;
  double ms_shape = 0.0;
  double ms_merge = 0.0;
};

struct StrokeSet {
  std::vector<Seed> seeds;      ///< Poisson samples on the covered pixels
  std::vector<Stroke> strokes;  ///< strokes[i] shaped from seeds[i]
  std::vector<Group> groups;    ///< every stroke index in exactly one group
  StrokeReport report;
};

/// Samples the canvas's covered pixels (object_id != kBackground; plus the background when
/// params.sampler.background_radius > 0) with radius from canvas.detail, shapes a stroke per seed and
/// merges the strokes into groups. Each stroke gets a random key from the seed (which also picks the end
/// its curved centre line starts from); colours are then jittered along the groups (jitter_stroke_colors)
/// and the groups binned into depth layers (assign_depth_layers). Same canvas, params and seed → same
/// output.
/// @param seed  the stage's one random stream (the sampler's, the stroke keys, the colour jitter)
/// @throws InputError when a canvas layer is missing or mis-sized, or any params are out of range.
StrokeSet make_strokes(const Canvas& canvas, const StrokeParams& params = {}, uint64_t seed = 1);

}  // namespace relievo
