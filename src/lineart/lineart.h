// render_lineart: the line-art hatching family (Rössl & Kobbelt, papers/line-art-rendering-3d-models.txt)
// over a rendered canvas: principal curvatures per vertex (optionally of a smoothed copy), the enhanced
// frame buffer, Gaussian-filtered direction fields, silhouettes from the zero contour of n·v, the
// segmentation into regions (automatic, or an edited segments.json), one fishbone per region,
// tone-mapped hatches in bit-reversed order, cross hatches in the dark, all as a vector Drawing; and the
// LIC image of the maximum-curvature field that the segmentation is edited over.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "canvas/render_canvas.h"
#include "lineart/fishbone.h"
#include "lineart/frame_buffer.h"
#include "lineart/lic.h"
#include "lineart/segmentation.h"
#include "lineart/tone_map.h"
#include "mesh/mesh.h"
#include "pipeline/stage_timer.h"
#include "vector/drawing.h"
#include "vector/plotter.h"

namespace relievo {

/// Sizes are fractions of the canvas width (so two resolutions give the same picture), as in the other
/// families; angles in degrees.
struct LineartParams {
  float spacing = 0.005f;                ///< distance of neighbouring ribs = stroke width w
  float edge_length = 0.5f;              ///< rib edge length h, in units of the spacing
  float c_min = 0.3f;                    ///< see ToneParams
  float c_max = 0.9f;                    ///< see ToneParams
  bool cross_hatches = true;             ///< cross hatches where the shade is below c_min
  int curvature_smooth = 3;              ///< umbrella steps on a copy of the mesh before the curvature fit
  float filter_sigma = 0.015f;           ///< Gaussian filter of the direction fields (standard deviation)
  int key_rib_every = 8;                 ///< automatic key-ribs every this many ribs
  float silhouette_width = 0.0025f;      ///< mean silhouette stroke width
  float crease_degrees = 50.0f;          ///< see SegmentParams
  float coherence_degrees = 30.0f;       ///< see SegmentParams
  float min_region = 0.02f;              ///< regions smaller than (min_region · width)² pixels are absorbed
  float min_coherence = 0.0f;            ///< backbones and ribs stay where the filtered maximum directions
                                         ///< agree at least this well (filter_directions' coherence)
  float lic_length = 0.02f;              ///< the LIC image's streamline length each way (1 to 256 pixels)
  std::optional<SegmentsFile> segments;  ///< an edited partition (segments.json) to draw instead of the
                                         ///< automatic one
};

struct LineartCounts {
  size_t regions = 0, ribs = 0, key_ribs = 0, hatches = 0, cross_hatches = 0, silhouettes = 0;
  size_t filler_ribs = 0;  ///< ribs started in the gaps where neighbouring ribs diverge (filler_ribs.h)
  double hatch_length = 0.0, cross_length = 0.0, silhouette_length = 0.0;  ///< ink centreline, pixels
  size_t fallback_vertices = 0;  ///< vertices whose curvature could not be fitted
};

struct LineartResult {
  Drawing drawing;                    ///< groups region-N-hatches, region-N-cross-hatches, silhouettes
  Segmentation segmentation;          ///< the regions used (their key_rib_seeds filled from the fishbones)
  std::vector<Fishbone> fishbones;    ///< one per region
  std::vector<HatchStrokes> strokes;  ///< one per region
  std::vector<StrokePath> silhouettes;
  Image<float> lic;  ///< LIC of the filtered maximum-curvature field (lic.h): grey, white off the model
  LineartCounts counts;
};

/// Checks the parameters' ranges. @throws InputError naming the field and its range.
void validate(const LineartParams& params);

/// Runs the family over `canvas` (rendered from `model`), timing its stages in `timer`.
/// @param curvatures  the model's smoothed_curvatures(model, params.curvature_smooth) when the caller has
///                    them already (e.g. computed beside the canvas render); null = computed here
/// @throws InputError for bad parameters or edited segments that do not fit the canvas
///         (edited_segmentation).
LineartResult render_lineart(const Mesh& model, const CanvasResult& canvas, const LineartParams& params,
                             uint64_t seed, StageTimer& timer, const PrincipalCurvatures* curvatures = nullptr);

/// The drawing's strokes as painted, for vector/plotter.h's visible_black: every region's ribs (each
/// black core with the white band painted just before it), then every region's cross hatches, then the
/// silhouettes — the order the drawing's groups paint them in.
std::vector<PaintedStroke> painted_strokes(const LineartResult& art);

/// report.json's "counts" object of a result.
nlohmann::json lineart_counts_json(const LineartCounts& counts);

}  // namespace relievo
