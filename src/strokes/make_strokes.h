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
  size_t singletons = 0;  ///< groups of one stroke
  size_t largest_group = 0;
  size_t restarts = 0;  ///< sampler fronts
  size_t fallback_directions = 0;
  double ms_sample = 0.0;
  double ms_shape = 0.0;
  double ms_merge = 0.0;
};

struct StrokeSet {
  std::vector<Seed> seeds;      ///< Poisson samples on the covered pixels
  std::vector<Stroke> strokes;  ///< strokes[i] shaped from seeds[i]
  std::vector<Group> groups;    ///< every stroke index in exactly one group
  std::vector<uint32_t> ids;    ///< strokes_from_seeds: strokes[i]'s stable id (empty from make_strokes)
  StrokeReport report;
};

/// Seeds a caller placed (surface seeds projected into a frame), each with a stable id and a footprint
/// scale.
struct KeyedSeeds {
  std::vector<Seed> seeds;
  std::vector<uint32_t> ids;  ///< one per seed, distinct: the stroke's key follows its id, not its index
  std::vector<float> scales;  ///< one per seed, in (0, 1]: multiplies the stroke's size (fading strokes)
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

/// As make_strokes on seeds given instead of sampled: strokes[i] is shaped from seeds.seeds[i], its size
/// multiplied by scales[i], its key drawn from the stream of ids[i] (so a stroke keeps its key, colour
/// jitter and start end in every frame that shows its seed); set.ids = seeds.ids. A scale shrinks the
/// whole footprint (size and centre line) about the stroke's position. Strokes are merged in
/// the order given (pass them sorted by id so groups follow the seeds).
/// @throws InputError as make_strokes, and when ids or scales do not match the seeds in count or a scale
///         is outside (0, 1].
StrokeSet strokes_from_seeds(const Canvas& canvas, const KeyedSeeds& seeds, const StrokeParams& params = {},
                             uint64_t seed = 1);

}  // namespace relievo
