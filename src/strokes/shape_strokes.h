// shape_strokes: turns Poisson seeds into oriented, coloured, weighted strokes read from the canvas
// (volumetric-strokes §2.2 for direction and weight; adaptive-stylization §4.1.2.3 for length, width and
// size).
#pragma once

#include <cstddef>
#include <vector>

#include "canvas/canvas.h"
#include "strokes/streamline.h"
#include "strokes/stroke.h"

namespace relievo {

/// Where a stroke's direction comes from.
enum class DirectionSource {
  contour,    ///< tangent of the nearest silhouette (canvas `tangent`); the volumetric-strokes default
  gradient,   ///< along the target image's edges: its luminance gradient turned 90° (the dissertation)
  curvature,  ///< the canvas `principal_direction` layer (projected principal curvature directions)
};

/// Which canvas colour a stroke takes: the lit appearance (painting: the shading painted in) or the
/// unlit base colour (reliefs, whose own relighting gives the shading).
enum class ColorSource { target, albedo };

struct ShapeParams {
  DirectionSource direction = DirectionSource::contour;
  ColorSource color = ColorSource::target;
  float weight_epsilon = 1.0f;  ///< px: weight = 1 / (ε + silhouette distance); > 0
  float size_min = 12.0f;       ///< px: stroke size where detail = 1
  float size_max = 40.0f;       ///< px: stroke size where detail = 0; >= size_min
  float length_max = 0.8f;      ///< relative length at strong gradients, in [0.5, 1]; width = 1 − length
  float gradient_full = 0.02f;  ///< luminance change per px at which the length reaches length_max; > 0
  /// px: half-size of the window directions are averaged over (Gaussian, σ = max(1, window/2), same-object
  /// pixels only); it irons out the pixel staircase a distance field has near the silhouette. 0 = bilinear.
  int direction_window = 4;
  /// px, 0 = off: blur the target image before colours are read, by a box of this radius where
  /// detail = 0 shrinking linearly to none where detail = 1 (detail as the blur mask), so low-detail
  /// regions abstract away. Only covered pixels are averaged, so the background never bleeds in.
  float blur_radius = 0.0f;
  /// Curved strokes: the centre line follows the direction field from the seed both ways (see
  /// trace_streamline); false = straight capsules along the seed's direction.
  bool curved = true;
  StreamlineParams streamline;
  /// Samples across the footprint (per centre-line point) whose colours are averaged into the stroke's
  /// one colour; 1 = the centre line only.
  int color_samples_across = 3;
};

struct ShapeReport {
  size_t strokes = 0;
  size_t fallback_directions = 0;  ///< strokes whose chosen direction was undefined and came from the contour
  double ms = 0.0;
};

struct ShapeResult {
  std::vector<Stroke> strokes;  ///< strokes[i] is shaped from seeds[i]
  ShapeReport report;
};

/// Shapes one stroke per seed, reading the canvas at the seed's pixel:
///  - direction: a unit axis from `params.direction`, averaged over the direction window. Directions are
///    undirected; tensor (doubled-angle) averaging makes that sign-blind, and the result is canonical: x > 0, or x = 0 and y > 0.
///    Where the chosen field is undefined (zero), the contour tangent is used; where that is undefined
///    too, the distance gradient turned 90° averaged over a 5×5 window, else (1, 0).
///  - weight = 1 / (ε + silhouette_distance), interpolated bilinearly;
///  - path (when params.curved): the streamline of the same direction field through the seed, of arc length
///    length_px − width_px, ending at silhouettes, object changes and sharp turns; length then follows the
///    traced arc (a line cut short makes a shorter stroke); direction becomes the path's chord;
///  - color = the mean of target or albedo (or the detail-masked blur of it) over the footprint: along the
///    centre line and across it, same-object pixels only;
///  - depth = the canvas depth at the seed;
///  - length = 0.5 + (length_max − 0.5) · min(1, |∇luminance| / gradient_full), where the gradient is
///    a central difference of the target's luminance over pixels of the same object; width = 1 − length;
///  - size = lerp(size_max, size_min, detail) px; object = object_id; detail = the seed's detail.
/// @throws InputError when a layer it needs is missing or not width × height (principal_direction only
///         for DirectionSource::curvature), or the params are out of range.
ShapeResult shape_strokes(const Canvas& canvas, const std::vector<Seed>& seeds, const ShapeParams& params = {});

/// The canonical representative of an undirected axis: unit, x > 0 or (x = 0 and y > 0). Zero stays zero.
glm::vec2 canonical_axis(glm::vec2 axis);

/// The angle in degrees, in [0, 90], between two undirected axes.
float axis_angle_degrees(glm::vec2 a, glm::vec2 b);

}  // namespace relievo
