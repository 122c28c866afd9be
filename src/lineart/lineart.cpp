#include "lineart/lineart.h"

#include <algorithm>
#include <cmath>
#include <future>
#include <string>

#include "core/error.h"
#include "core/parallel.h"
#include "core/report.h"
#include "lineart/direction_field.h"
#include "lineart/silhouette_lines.h"

namespace relievo {

namespace {

void check(float value, float lo, float hi, const char* name) {
  check_range(value, lo, hi, std::string("lineart.") + name);
}

// Filter weight: the curvature anisotropy (|κ1| − |κ2|) / (|κ1| + |κ2|), floored so that umbilic
// patches still take a smooth average of their neighbourhood.
Image<float> anisotropy(const EnhancedFrameBuffer& fb) {
  Image<float> weight(fb.width, fb.height, 0.0f);
  for (size_t i = 0; i < weight.pixels.size(); ++i) {
    const float k1 = fb.max_curvature.pixels[i], k2 = fb.min_curvature.pixels[i];
    weight.pixels[i] = std::max((k1 - k2) / (k1 + k2 + 1e-12f), 0.05f);
  }
  return weight;
}

struct Fields {
  Image<glm::vec2> max_direction, min_direction;
  Image<float> coherence, shade;
};

Fields filtered_fields(const EnhancedFrameBuffer& fb, const LineartParams& params) {
  const float sigma = params.filter_sigma * float(fb.width);
  const Image<float> weight = anisotropy(fb);
  Fields f;
  f.max_direction = filter_directions(fb.max_direction, weight, fb.object_id, sigma, &f.coherence);
  f.min_direction = filter_directions(fb.min_direction, weight, fb.object_id, sigma);
  f.shade = box_gaussian_blur(fb.shade, 1.0f);
  return f;
}

constexpr int kRefinementRounds = 4;
constexpr float kBoundaryTolerance = 0.75f;  // pixels

size_t min_region_area(const LineartParams& params, int width) {
  const float side = params.min_region * float(width);
  return size_t(std::max(1.0f, side * side));
}

FishboneParams fishbone_params(const LineartParams& params, int width) {
  FishboneParams p;
  p.spacing = params.spacing * float(width);
  p.edge_length = params.edge_length * p.spacing;
  p.key_rib_every = params.key_rib_every;
  p.max_steps = 4 * width;
  return p;
}

// Marks the pixels of each region from `first` on that lie within `radius` of one of its own ribs or
// filler ribs.
void mark_reached(const std::vector<Fishbone>& fishbones, size_t first, const Image<int32_t>& labels,
                  float radius, Image<uint8_t>* reached) {
  const int r = int(std::ceil(radius));
  auto mark = [&](const Rib& rib, int32_t id) {
    for (glm::vec2 p : rib.polyline()) {
      const int cx = int(std::floor(p.x)), cy = int(std::floor(p.y));
      for (int y = cy - r; y <= cy + r; ++y)
        for (int x = cx - r; x <= cx + r; ++x)
          if (labels.contains(x, y) && labels(x, y) == id &&
              glm::length(glm::vec2(float(x) + 0.5f, float(y) + 0.5f) - p) <= radius)
            (*reached)(x, y) = 1;
    }
  };
  for (size_t id = first; id < fishbones.size(); ++id) {
    for (const Rib& rib : fishbones[id].ribs) mark(rib, int32_t(id));
    for (const Rib& rib : fishbones[id].fillers) mark(rib, int32_t(id));
  }
}

// Fishbones for regions [first, end) of the segmentation; automatic key-rib seeds are recorded.
void build_fishbones(const Fields& fields, const FishboneParams& fish, float min_coherence, size_t first,
                     LineartResult* result) {
  const size_t regions = result->segmentation.regions.size();
  result->fishbones.resize(regions);
  parallel_for(regions - first, 0, [&](size_t i) {
    const size_t r = first + i;
    Region& region = result->segmentation.regions[r];
    const TraceDomain domain{&result->segmentation.labels, int32_t(r), &fields.coherence, min_coherence};
    result->fishbones[r] = build_fishbone(fields.max_direction, fields.min_direction, domain,
                                          region.backbone_seed, region.key_rib_seeds, fish);
    // The automatic key-ribs, for segments.json; the backbone's ends always get one and are left out.
    const Fishbone& fish_r = result->fishbones[r];
    if (region.key_rib_seeds.empty())
      for (int k : fish_r.key_samples)
        if (k > 0 && k + 1 < int(fish_r.backbone.size()))
          region.key_rib_seeds.push_back(fish_r.backbone[size_t(k)]);
  });
}

// The silhouette strokes and the LIC image of a result, each timed.
void silhouettes_and_lic(const EnhancedFrameBuffer& fb, const Fields& fields, const LineartParams& params,
                         uint64_t seed, LineartResult* result, double* silhouette_ms, double* lic_ms) {
  const float width = float(fb.width);
  Stopwatch clock;
  SilhouetteStrokeParams silhouette;
  silhouette.width = params.silhouette_width * width;
  if (silhouette.width > 0.0f)
    result->silhouettes = silhouette_strokes(zero_contours(contour_field(fb)), silhouette, seed);
  *silhouette_ms = clock.lap_ms();
  LicParams lic;
  lic.length = std::clamp(params.lic_length * width, 1.0f, 256.0f);
  result->lic = line_integral_convolution(fields.max_direction, fb.object_id, seed, lic);
  *lic_ms = clock.lap_ms();
}

// Every region's hatches and cross hatches from its fishbone and the shade, in bit-reversed rib order.
void tone_map_regions(const Fields& fields, const FishboneParams& fish, const LineartParams& params,
                      LineartResult* result) {
  ToneParams tone;
  tone.width = fish.spacing;
  tone.c_min = params.c_min;
  tone.c_max = params.c_max;
  tone.cross_hatches = params.cross_hatches && params.c_min > 0.0f;
  tone.cross_every = std::max(1, int(std::lround(1.0f / params.edge_length)));
  result->strokes.resize(result->fishbones.size());
  parallel_for(result->fishbones.size(), 0, [&](size_t r) {
    result->strokes[r] = tone_map(result->fishbones[r], fields.shade, tone,
                                  bit_reversed_order(result->fishbones[r].ribs.size()));
  });
}

}  // namespace

void validate(const LineartParams& p) {
  check(p.spacing, 0.001f, 0.1f, "spacing");
  check(p.edge_length, 0.1f, 2.0f, "edge_length");
  check(p.c_min, 0.0f, 1.0f, "c_min");
  check(p.c_max, p.c_min, 1.0f, "c_max");
  check(float(p.curvature_smooth), 0.0f, 1000.0f, "curvature_smooth");
  check(p.filter_sigma, 0.0f, 0.1f, "filter_sigma");
  check(float(p.key_rib_every), 1.0f, 1000.0f, "key_rib_every");
  check(p.silhouette_width, 0.0f, 0.05f, "silhouette_width");
  check(p.crease_degrees, 0.0f, 180.0f, "crease_degrees");
  check(p.coherence_degrees, 0.0f, 90.0f, "coherence_degrees");
  check(p.min_region, 0.0f, 1.0f, "min_region");
  check(p.min_coherence, 0.0f, 1.0f, "min_coherence");
  check(p.lic_length, 0.0f, 1.0f, "lic_length");
}

LineartResult render_lineart(const Mesh& model, const CanvasResult& canvas, const LineartParams& params,
                             uint64_t seed, StageTimer& timer, const PrincipalCurvatures* given) {
  validate(params);
  const int width = canvas.canvas.width;
  PrincipalCurvatures own;
  if (!given) {
    timer.begin("curvature");
    own = smoothed_curvatures(model, params.curvature_smooth);
  }
  const PrincipalCurvatures& curvatures = given ? *given : own;
  timer.begin("frame_buffer");
  const EnhancedFrameBuffer fb = enhanced_frame_buffer(model, canvas.canvas, canvas.camera, curvatures);
  timer.begin("filter");
  const Fields fields = filtered_fields(fb, params);

  LineartResult result;
  result.counts.fallback_vertices = curvatures.fallback_vertices;
  // The silhouettes and the LIC image read only the frame buffer and the fields: they are computed on a
  // second thread beside the segmentation and the fishbones (the future waits for them on every exit).
  double silhouette_ms = 0.0, lic_ms = 0.0;
  std::future<void> side = std::async(std::launch::async, [&] {
    silhouettes_and_lic(fb, fields, params, seed, &result, &silhouette_ms, &lic_ms);
  });

  timer.begin("segments");
  if (params.segments) {
    result.segmentation = edited_segmentation(*params.segments, fb);
  } else {
    SegmentParams segment;
    segment.crease_degrees = params.crease_degrees;
    segment.coherence_degrees = params.coherence_degrees;
    segment.min_area = min_region_area(params, width);
    segment.seed_coherence = params.min_coherence;
    segment.simplify = kBoundaryTolerance;
    result.segmentation = segment_image(fb, fields.max_direction, fields.coherence, segment);
  }

  timer.begin("fishbones");
  const FishboneParams fish = fishbone_params(params, width);
  build_fishbones(fields, fish, params.min_coherence, 0, &result);
  // The automatic partition is refined where a fishbone leaves part of its region bare: those parts
  // become regions of their own, with fishbones of their own (a few rounds).
  // Pixels reached stay reached: a split only moves unreached pixels into new regions.
  Image<uint8_t> reached(width, canvas.canvas.height, 0);
  size_t marked = 0;
  for (int round = 0; round < kRefinementRounds && !params.segments; ++round) {
    const size_t first = result.segmentation.regions.size();
    mark_reached(result.fishbones, marked, result.segmentation.labels, 1.0f * fish.spacing, &reached);
    marked = first;
    if (split_unreached(reached, fields.coherence, params.min_coherence, min_region_area(params, width),
                        &result.segmentation) == 0)
      break;
    build_fishbones(fields, fish, params.min_coherence, first, &result);
  }
  if (!params.segments) trace_boundaries(kBoundaryTolerance, &result.segmentation);
  const size_t regions = result.segmentation.regions.size();
  if (!params.segments) keep_seeds_inside(fb, &result.segmentation);

  timer.begin("tone");
  tone_map_regions(fields, fish, params, &result);

  timer.begin("silhouettes_lic_wait");
  side.get();
  timer.add("silhouettes", silhouette_ms);  // beside the segmentation: not part of the total
  timer.add("lic", lic_ms);

  result.drawing.width = width;
  result.drawing.height = canvas.canvas.height;
  for (size_t r = 0; r < regions; ++r)
    result.drawing.groups.push_back(
        hatch_group(result.strokes[r], "region-" + std::to_string(r) + "-hatches"));
  for (size_t r = 0; r < regions; ++r)
    result.drawing.groups.push_back(
        black_group(result.strokes[r].cross, "region-" + std::to_string(r) + "-cross-hatches"));
  result.drawing.groups.push_back(black_group(result.silhouettes, "silhouettes"));
  timer.end();

  LineartCounts& counts = result.counts;
  counts.regions = regions;
  for (size_t r = 0; r < regions; ++r) {
    counts.ribs += result.fishbones[r].ribs.size();
    counts.filler_ribs += result.fishbones[r].fillers.size();
    counts.key_ribs += result.fishbones[r].key_samples.size();
    counts.hatches += result.strokes[r].cores.size();
    counts.cross_hatches += result.strokes[r].cross.size();
    counts.hatch_length += ink_length(result.strokes[r].cores);
    counts.cross_length += ink_length(result.strokes[r].cross);
  }
  counts.silhouettes = result.silhouettes.size();
  counts.silhouette_length = ink_length(result.silhouettes);
  return result;
}

std::vector<PaintedStroke> painted_strokes(const LineartResult& art) {
  std::vector<PaintedStroke> painted;
  for (const HatchStrokes& region : art.strokes)
    for (size_t i = 0; i < region.cores.size(); ++i)
      painted.push_back({region.cores[i], region.bands[i].widths.empty() ? 0.0f : region.bands[i].widths[0]});
  for (const HatchStrokes& region : art.strokes)
    for (const StrokePath& s : region.cross) painted.push_back({s, 0.0f});
  for (const StrokePath& s : art.silhouettes) painted.push_back({s, 0.0f});
  return painted;
}

nlohmann::json lineart_counts_json(const LineartCounts& c) {
  return {{"regions", c.regions},
          {"ribs", c.ribs},
          {"filler_ribs", c.filler_ribs},
          {"key_ribs", c.key_ribs},
          {"hatches", c.hatches},
          {"cross_hatches", c.cross_hatches},
          {"silhouettes", c.silhouettes},
          {"strokes", c.hatches + c.cross_hatches + c.silhouettes},
          {"ink_length_px",
           {{"hatches", c.hatch_length},
            {"cross_hatches", c.cross_length},
            {"silhouettes", c.silhouette_length},
            {"total", c.hatch_length + c.cross_length + c.silhouette_length}}},
          {"curvature_fallback_vertices", c.fallback_vertices}};
}

}  // namespace relievo
