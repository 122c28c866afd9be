// stroke_colors: one colour per stroke with a painter's variation — each stroke's footprint-mean colour
// (shape_strokes) jittered in lightness, chroma and hue, seeded per stroke; along a merged group the
// jitter drifts from stroke to stroke, as the paint on a loaded brush changes while it is laid down.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "strokes/stroke.h"

namespace relievo {

struct StrokeColorParams {
  float lightness_jitter = 0.03f;  ///< ± OKLab lightness (0 black … 1 white) per stroke; ≥ 0
  float chroma_jitter = 0.12f;     ///< ± fraction of the stroke's OKLab chroma; in [0, 1]
  float hue_jitter = 6.0f;         ///< ± degrees of OKLab hue; in [0, 180]
  /// In [0, 1]: the share of a member's jitter carried over from the member before it in its group
  /// (0 = independent strokes, 1 = the whole group shares its first stroke's); the rest is fresh, so every
  /// stroke's jitter has the same spread.
  float group_drift = 0.6f;
};

/// Jitters every stroke's colour (in place, clamped to [0, 1]) and refreshes each group's mean_color.
/// The jitter of a stroke comes from its key (Stroke::key), so it is the same for any thread count.
/// @throws InputError when the params are out of range or a group holds a bad stroke index.
void jitter_stroke_colors(std::vector<Stroke>* strokes, std::vector<Group>* groups, const StrokeColorParams& params = {});

/// Linear RGB → OKLab (L, a, b) and back.
glm::vec3 linear_to_oklab(glm::vec3 rgb);
glm::vec3 oklab_to_linear(glm::vec3 lab);

}  // namespace relievo
