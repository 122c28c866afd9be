// The pencil-sketch family (Wang, Bao, Zhou, Peng & Xu, "Automatic image-based pencil sketch
// rendering"): a grey picture → tone preprocessing (sharpening, contrast curve, ten levels) → the L/L
// feature lines' dense direction field → representative and interpolated stroke paths per region →
// pencil strokes on paper (graphite / clay pencils, tip polygon, fractional density, paper grain,
// overlay, wiping) with the intensity rule's artificial light. Every per-region setting (pencil, cell
// size, density, k1, k2) comes from a label image and a list of SketchRegion; pixels labelled -1 use
// SketchParams::defaults.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/image.h"
#include "core/png.h"
#include "pipeline/stage_timer.h"
#include "sketch/feature_lines.h"
#include "sketch/pencil.h"
#include "sketch/regions.h"
#include "sketch/stroke_paths.h"
#include "sketch/tone.h"
#include "vector/drawing.h"

namespace relievo {

/// Every parameter of a sketch, with the defaults the command uses.
struct SketchParams {
  float sharpen = 0.6f;        ///< high-band sharpening amount, [0, 4]
  float sharpen_sigma = 2.0f;  ///< its Gaussian, pixels, [0.5, 16]
  ContrastCurve contrast;      ///< w1, w2
  FeatureLineParams lines;     ///< ε, σ, threshold
  StrokePathParams strokes;    ///< lengths, spread, strokes per cell
  PencilParams pencil;         ///< tip, stamp spacing, tapers
  PaperParams paper;           ///< grain, roughness
  LightParams light;           ///< I_light, w, β
  /// Graphite points per stamp at tone level 0, [0, 64]. Level s gets the share −ln t_s / −ln t_0 of it
  /// (t_s its grey mapped onto [0.06, 1]), times N_ref / N of its cell clamped to [0.5, 2] (a cell drawn
  /// with more strokes than the reference count draws each lighter).
  float density_max = 16.0f;
  float wipe = 0.35f;        ///< wiping amount in smooth dark parts, [0, 1] (0: none)
  float wipe_radius = 5.0f;  ///< half side of the wiping square, pixels, [1, 64]
  int detail_grades = 4;     ///< pencil grades harder where the detail layer is 1, [0, 18]
  SketchRegion defaults;     ///< the default region's pencil, cell size, density, k1, k2
};

/// What a sketch is drawn from.
struct SketchInput {
  Image<float> luminance;  ///< [0, 1], the picture's size
  Image<float> detail;     ///< empty, or [0, 1] per pixel: finer (harder) pencils, more strokes
  Image<int32_t> labels;   ///< empty (every pixel default), or an index into regions / -1
  std::vector<SketchRegion> regions;
};

/// Counts of a sketch.
struct SketchCounts {
  StrokePathCounts paths;
  size_t strokes = 0, drawn = 0;  ///< stroke paths, and those that leave graphite (tone level < 9)
  size_t edge_pixels = 0, line_pixels = 0;
  size_t graphite_points = 0, wipes = 0;
  std::vector<size_t> strokes_per_grade = std::vector<size_t>(kPencilGrades, 0);
};

/// A sketch and what it was drawn with.
struct SketchResult {
  Image<float> picture;   ///< [0, 1], 1 = white paper
  Image<float> tone;      ///< the preprocessed luminance (sharpened, contrast curve)
  Image<uint8_t> levels;  ///< its tone levels 0 … 9
  FeatureLines lines;
  std::vector<SketchStroke> strokes;
  std::vector<StrokeInk> inks;         ///< one per stroke
  std::vector<uint8_t> stroke_levels;  ///< one per stroke: the tone level of its intensity I (§3.4)
  SketchCounts counts;
};

/// Draws the sketch. Stages are timed on `timer` when given ("tone", "feature_lines", "stroke_paths",
/// "pencil", "paper", "wipe"). The same input, parameters and seed give the same picture at any
/// thread count.
/// @throws InputError for an empty luminance image, layers of another size, labels outside
///         [-1, regions), an unknown pencil or a parameter outside its range.
SketchResult render_sketch(const SketchInput& input, const SketchParams& params, uint64_t seed,
                           StageTimer* timer = nullptr);

/// direction.png: every feature segment in its direction's colour (eight hues around the wheel, edges
/// full, lines lighter) on white.
Image<Rgb8> direction_image(const FeatureLines& lines);

/// strokes.svg's drawing: one group per pencil grade and tone level ("pencil-2B-level-3", fill
/// opacity from the density), every stroke an outline of its tip's width tapered like its pressure.
Drawing sketch_drawing(const SketchResult& sketch, const SketchParams& params);

}  // namespace relievo
