#include "strokes/make_strokes.h"

#include <algorithm>
#include <string>

#include "core/error.h"
#include "core/rng.h"
#include "strokes/depth_layers.h"

namespace relievo {

StrokeSet make_strokes(const Canvas& canvas, const StrokeParams& params, uint64_t seed) {
  if (canvas.object_id.width != canvas.width || canvas.object_id.height != canvas.height ||
      canvas.detail.width != canvas.width || canvas.detail.height != canvas.height)
    throw InputError("canvas", "the object_id and detail layers must be " + std::to_string(canvas.width) + "x" +
                                   std::to_string(canvas.height));
  Image<uint8_t> mask(canvas.width, canvas.height, 0);
  for (size_t i = 0; i < mask.pixels.size(); ++i) mask.pixels[i] = canvas.object_id.pixels[i] != kBackground;

  StrokeSet set;
  SampleResult samples = sample_poisson(canvas.detail, mask, params.sampler, seed);
  set.seeds = std::move(samples.seeds);
  ShapeResult shaped = shape_strokes(canvas, set.seeds, params.shape);
  set.strokes = std::move(shaped.strokes);
  // One key per stroke from its own stream, so a stroke's randomness does not depend on the others.
  for (size_t i = 0; i < set.strokes.size(); ++i) {
    Stroke& s = set.strokes[i];
    s.key = Rng(seed, 0x7374726fu + i).next();
    if ((s.key & 1u) && s.path_points >= 2) std::reverse(s.path.begin(), s.path.begin() + s.path_points);
  }
  MergeResult merged = merge_strokes(set.strokes, params.merge);
  set.groups = std::move(merged.groups);
  jitter_stroke_colors(&set.strokes, &set.groups, params.colors);
  assign_depth_layers(set.strokes, &set.groups, params.depth_layers);

  StrokeReport& r = set.report;
  r.seeds = set.seeds.size();
  r.strokes = set.strokes.size();
  r.groups = set.groups.size();
  r.singletons = merged.report.singletons;
  r.largest_group = merged.report.largest;
  r.restarts = samples.report.restarts;
  r.fallback_directions = shaped.report.fallback_directions;
  r.ms_sample = samples.report.ms;
  r.ms_shape = shaped.report.ms;
  r.ms_merge = merged.report.ms;
  return set;
}

}  // namespace relievo
