// streamline: the curved centre line of a stroke — a short streamline of a sign-free direction field
// traced from the seed both ways, so a stroke bends with the form as a painter's does instead of being a
// straight capsule (volumetric-strokes §2.2: "each stroke is generated from a seed and follows the stroke
// vector bi-directionally").
#pragma once

#include <array>
#include <functional>

#include <glm/glm.hpp>

#include "strokes/stroke.h"

namespace relievo {

struct StreamlineParams {
  int steps = 8;                   ///< steps of the whole line, in [2, kStrokePathPoints − 1]
  float max_turn_degrees = 30.0f;  ///< a step that turns more than this from the last one ends that side
  /// A step that would leave its side heading more than this from the seed's axis ends that side, so a
  /// line bends at most twice this end to end and never curls into a spiral about a field singularity.
  float max_bend_degrees = 180.0f;
};

/// A traced centre line.
struct Streamline {
  std::array<glm::vec2, kStrokePathPoints> points{};  ///< from the backward end to the forward end
  int count = 0;                                      ///< points used, ≥ 1 (the seed alone when stuck)
  int seed_index = 0;                                 ///< points[seed_index] is the seed
  float length = 0.0f;                                ///< arc length, same units as the seed
};

/// An axis field: a unit axis at p (either sign), or zero where the field is undefined.
using AxisField = std::function<glm::vec2(glm::vec2 p)>;
/// Whether the straight step from a to b stays on the stroke's surface (same object, no silhouette).
using StepTest = std::function<bool(glm::vec2 a, glm::vec2 b)>;

/// Traces a line of arc length `length` through `seed`, starting along `axis`: half of the steps forward,
/// half backward, each a midpoint (RK2) step of length / steps. Every field sample is flipped to agree with
/// the current heading, so a sign-free field gives a consistent line; an undefined sample keeps the
/// heading. A side ends when a step fails `stays`, turns more than max_turn_degrees, or would head more
/// than max_bend_degrees away from the seed's axis (that side's starting heading); the steps it did
/// not take go to the other side, so the line keeps its length unless both sides end.
/// @throws InputError when params.steps is out of range or an angle is outside (0, 180].
Streamline trace_streamline(glm::vec2 seed, glm::vec2 axis, float length, const AxisField& field,
                            const StepTest& stays, const StreamlineParams& params = {});

/// The point at arc length s (clamped to [0, total]) along the polyline points[0 … count).
glm::vec2 point_at_arc(const glm::vec2* points, int count, float s);

}  // namespace relievo
