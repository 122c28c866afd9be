#include "strokes/make_strokes.h"

#include <algorithm>
#include <string>

#include "core/error.h"
#include "core/rng.h"
#include "strokes/depth_layers.h"

namespace relievo {

namespace {

void check_layers(const Canvas& canvas) {
  if (canvas.object_id.width != canvas.width || canvas.object_id.height != canvas.height ||
      canvas.detail.width != canvas.width || canvas.detail.height != canvas.height)
    throw InputError("canvas", "the object_id and detail layers must be " + std::to_string(canvas.width) +
                                   "x" + std::to_string(canvas.height));
}

// Shapes set->seeds into strokes keyed by `stream_of(i)` (sizes times `scales` when given), then merges,
// jitters and layers them. Scaling comes before the merge, so a fading stroke's smaller footprint is what
// its group is built from.
template <class Stream>
void shape_and_group(const Canvas& canvas, const StrokeParams& params, uint64_t seed, Stream stream_of,
                     const std::vector<float>* scales, StrokeSet* set) {
  ShapeResult shaped = shape_strokes(canvas, set->seeds, params.shape);
  set->strokes = std::move(shaped.strokes);
  // One key per stroke from its own stream, so a stroke's randomness does not depend on the others.
  for (size_t i = 0; i < set->strokes.size(); ++i) {
    Stroke& s = set->strokes[i];
    s.key = Rng(seed, 0x7374726fu + stream_of(i)).next();
    if ((s.key & 1u) && s.path_points >= 2) std::reverse(s.path.begin(), s.path.begin() + s.path_points);
    if (scales) {  // the whole footprint shrinks about the stroke's position, centre line included
      const float scale = (*scales)[i];
      s.size *= scale;
      for (int k = 0; k < s.path_points; ++k) s.path[k] = s.position + scale * (s.path[k] - s.position);
    }
  }
  MergeResult merged = merge_strokes(set->strokes, params.merge);
  set->groups = std::move(merged.groups);
  jitter_stroke_colors(&set->strokes, &set->groups, params.colors);
  assign_depth_layers(set->strokes, &set->groups, params.depth_layers);

  StrokeReport& r = set->report;
  r.seeds = set->seeds.size();
  r.strokes = set->strokes.size();
  r.groups = set->groups.size();
  r.singletons = merged.report.singletons;
  r.largest_group = merged.report.largest;
  r.fallback_directions = shaped.report.fallback_directions;
  r.ms_shape = shaped.report.ms;
  r.ms_merge = merged.report.ms;
}

}  // namespace

StrokeSet make_strokes(const Canvas& canvas, const StrokeParams& params, uint64_t seed) {
  check_layers(canvas);
  Image<uint8_t> mask(canvas.width, canvas.height, 0);
  for (size_t i = 0; i < mask.pixels.size(); ++i) mask.pixels[i] = canvas.object_id.pixels[i] != kBackground;

  StrokeSet set;
  SampleResult samples = sample_poisson(canvas.detail, mask, params.sampler, seed);
  set.seeds = std::move(samples.seeds);
  shape_and_group(
      canvas, params, seed, [](size_t i) { return uint64_t(i); }, nullptr, &set);
  set.report.restarts = samples.report.restarts;
  set.report.ms_sample = samples.report.ms;
  return set;
}

StrokeSet strokes_from_seeds(const Canvas& canvas, const KeyedSeeds& seeds, const StrokeParams& params,
                             uint64_t seed) {
  check_layers(canvas);
  if (seeds.ids.size() != seeds.seeds.size() || seeds.scales.size() != seeds.seeds.size())
    throw InputError("seeds", "ids and scales must match the seeds in count");
  for (float scale : seeds.scales)
    if (!(scale > 0.0f && scale <= 1.0f)) throw InputError("seeds", "a footprint scale is outside (0, 1]");
  StrokeSet set;
  set.seeds = seeds.seeds;
  set.ids = seeds.ids;
  shape_and_group(
      canvas, params, seed, [&](size_t i) { return uint64_t(seeds.ids[i]); }, &seeds.scales, &set);
  return set;
}

}  // namespace relievo
