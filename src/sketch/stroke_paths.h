// Stroke paths of the pencil sketch (Wang et al., §3.3): over each region a uniform two-layer grid —
// bottom cells of the region's cell size (15–36 px), top cells their 3 × 3 subdivision. Every top cell
// gets a representative vector from the four-bit codes of the feature segments in it,
// D = l · (Σ (q1 − q2), Σ (q3 − q4)), l a seeded random length factor; a top cell with fewer than
// min_segments widens to its eight neighbours, or stays blank. Every bottom cell then gets N ∝ k1·g + k2·h
// interpolated strokes (g its mean darkness, h the entropy of its differential histogram), placed with
// a Gaussian around its representative vectors and following their inverse-distance blend.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "core/image.h"
#include "sketch/feature_lines.h"
#include "sketch/regions.h"

namespace relievo {

/// Parameters of the stroke generation common to every region.
struct StrokePathParams {
  float length_min = 0.4f;  ///< representative length λ, least, in bottom-cell widths, (0, 4]
  float length_max = 0.9f;  ///< and most (λ uniform in between), >= length_min, <= 4
  float spread = 0.6f;      ///< σ of the placement around a representative, in top-cell widths, (0, 4]
  float strokes_per_cell = 28.0f;  ///< interpolated strokes of a bottom cell at k1·g + k2·h = 1, [0, 1000]
  float hatch_degrees = 60.0f;     ///< direction of strokes in cells with no feature nearby (screen angle)
  int bends = 4;                   ///< straight pieces of a stroke following the blended field, [1, 16]
  int min_segments = 3;            ///< fewer segments than this in a top cell count as none (noise), [1, 81]
  float detail_density = 1.0f;     ///< extra strokes where the detail layer is 1 (N × (1 + this · detail))
};

/// One stroke path.
struct SketchStroke {
  std::vector<glm::vec2> points;  ///< centreline, image pixels (x right, y down), >= 2 points
  int32_t region = -1;            ///< index into the regions, -1 = the default region
  bool representative = false;    ///< a top cell's representative vector (else interpolated)
  float cell_count = 0.0f;        ///< N of its bottom cell (strokes wanted there, fractional)
};

/// Per-pixel inputs of the stroke generation.
struct StrokeField {
  const FeatureLines& lines;     ///< the dense direction field
  const Image<float>& tone;      ///< the preprocessed luminance, [0, 1]
  const Image<int32_t>* labels;  ///< region of each pixel (-1 = default); null: all default
  const Image<float>* detail;    ///< optional detail in [0, 1] (denser strokes); null: none
};

/// Counts of the stroke generation.
struct StrokePathCounts {
  size_t bottom_cells = 0, top_cells = 0;
  size_t widened_cells = 0;  ///< top cells whose representative came from their neighbours
  size_t blank_cells = 0;    ///< top cells left blank
  size_t representatives = 0, interpolated = 0;
  size_t hatched_cells = 0;  ///< bottom cells without any representative nearby (default hatch)
};

/// The strokes of every region, in a fixed order (region, then bottom cell row-major, representatives
/// before interpolated strokes); the same for any thread count. `regions[i]` holds region i's cell
/// size, density, k1, k2; `fallback` the default region's.
/// @throws InputError when the images differ in size or a cell size lies outside [15, 36].
std::vector<SketchStroke> stroke_paths(const StrokeField& field, const std::vector<SketchRegion>& regions,
                                       const SketchRegion& fallback, const StrokePathParams& params,
                                       uint64_t seed, StrokePathCounts* counts = nullptr);

/// The entropy of a set of pixels' differential histogram (horizontal and vertical neighbour
/// differences of `tone` in 16 bins over [−0.25, 0.25], the ends open), divided by log2 16: [0, 1].
/// `inside(x, y)` selects the pixels of the box [x0, x1) × [y0, y1).
template <class Inside>
float differential_entropy(const Image<float>& tone, glm::ivec2 lo, glm::ivec2 hi, Inside inside);

}  // namespace relievo

#include "sketch/stroke_entropy.inl"
