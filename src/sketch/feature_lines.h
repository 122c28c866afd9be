// Feature lines of the pencil sketch (Wang et al., §3.2): Logical/Linear operators after Iverson &
// Zucker find edges (zero-order discontinuities: a step between a darker and a lighter side) and lines
// (first-order discontinuities, creases: a thin dark or light ridge) separately. Each operator is a
// logical AND of linear directional-derivative responses across the curve, within a cross-section
// [−ε, ε] of the smoothed image (Gσ * I):
//   edge: the derivative across is positive at the centre and nowhere within ±ε turns clearly against
//         it (the profile is a monotone step inside 2ε), the response being that derivative;
//   line: the profile rises within ε on one side and falls within ε on the other (a crease narrower
//         than 2ε), the response being the smaller of the two slopes (the AND of both).
// Four normal orientations are tried per pixel; the strongest response is kept, thinned to its local
// maximum across the curve and thresholded. The result is a dense field of short segments, one per
// pixel where a feature lies, in the eight directions of the paper's Fig. 4 (to an 8-neighbour: length 1
// or √2).
#pragma once

#include <cstdint>
#include <glm/glm.hpp>

#include "core/image.h"

namespace relievo {

/// Parameters of the L/L operators.
struct FeatureLineParams {
  float separation = 3.0f;  ///< ε: half width of the cross-section, pixels, in [1, 32]
  float sigma = 1.0f;       ///< σ of the Gaussian that sets the noise sensitivity, pixels, in [0.3, 16]
  float threshold = 0.02f;  ///< least response kept: luminance change per pixel, in [0, 1]
  float tolerance = 0.2f;   ///< an edge's profile may turn against it by this share of its slope, [0, 1]
  bool edges = true;        ///< detect edges
  bool lines = true;        ///< detect lines
};

/// What a feature pixel is.
enum class FeatureKind : uint8_t { none = 0, edge = 1, dark_line = 2, light_line = 3 };

/// The dense direction field.
struct FeatureLines {
  Image<uint8_t> direction;  ///< 0 where no feature, else the Fig. 4 direction 1 … 8 of the segment
  Image<uint8_t> kind;       ///< a FeatureKind per pixel
  Image<float> strength;     ///< the operator's response (luminance per pixel), 0 where none
  size_t edges = 0;          ///< pixels holding an edge segment
  size_t lines = 0;          ///< pixels holding a line segment
};

/// The L/L feature lines of a luminance image (values in [0, 1]). Edge segments run with the darker
/// side on their left as seen on screen; dark-line segments point into directions 1, 2, 3, 8 (x right
/// or up), light-line segments the opposite ones.
/// @throws InputError for an empty image or parameters out of range.
FeatureLines feature_lines(const Image<float>& luminance, const FeatureLineParams& params = {});

/// The step of direction 1 … 8 (x right, y down): 1 (1,0), 2 (1,−1), 3 (0,−1), 4 (−1,−1), 5 (−1,0),
/// 6 (−1,1), 7 (0,1), 8 (1,1) — counter-clockwise on screen from the right.
glm::ivec2 direction_step(int direction);

/// The paper's four-bit code q1 q2 q3 q4 of direction 1 … 8 (1000, 1001, 0001, 0101, 0100, 0110, 0010,
/// 1010), bit 3 = q1: the step is (q1 − q2, q3 − q4) in x right, y down.
uint8_t direction_code(int direction);

/// The direction 1 … 8 nearest a non-zero vector (x right, y down).
int quantize_direction(glm::vec2 vector);

}  // namespace relievo
