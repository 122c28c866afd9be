#include "strokes/streamline.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "core/error.h"

namespace relievo {

namespace {

// One side of the line: its points outward from the seed and its heading.
struct Side {
  std::array<glm::vec2, kStrokePathPoints> points{};
  int count = 0;  // points beyond the seed
  glm::vec2 position{0.0f}, heading{0.0f};
  glm::vec2 start{0.0f};  // the heading it set out with (± the seed's axis)
  bool ended = false;
};

struct Limits {
  float cos_turn = -1.0f;  // of the largest turn between two steps
  float cos_bend = -1.0f;  // of the largest angle to the starting heading
};

// The field at p flipped to agree with the heading; the heading itself where the field is undefined.
glm::vec2 aligned(const AxisField& field, glm::vec2 p, glm::vec2 heading) {
  const glm::vec2 a = field(p);
  const float length = glm::length(a);
  if (!(length > 1e-6f) || !std::isfinite(length)) return heading;
  return glm::dot(a, heading) < 0.0f ? -a / length : a / length;
}

// Takes up to `budget` midpoint steps of length h; returns the steps taken.
int advance(Side* side, int budget, float h, const Limits& limits, const AxisField& field,
            const StepTest& stays) {
  int taken = 0;
  while (taken < budget && !side->ended) {
    const glm::vec2 a = aligned(field, side->position, side->heading);
    const glm::vec2 b = aligned(field, side->position + 0.5f * h * a, a);
    const glm::vec2 next = side->position + h * b;
    if (glm::dot(b, side->heading) < limits.cos_turn || glm::dot(b, side->start) < limits.cos_bend ||
        !stays(side->position, next)) {
      side->ended = true;
      break;
    }
    side->points[size_t(side->count++)] = next;
    side->position = next;
    side->heading = b;
    ++taken;
  }
  return taken;
}

}  // namespace

Streamline trace_streamline(glm::vec2 seed, glm::vec2 axis, float length, const AxisField& field,
                            const StepTest& stays, const StreamlineParams& params) {
  if (params.steps < 2 || params.steps > kStrokePathPoints - 1)
    throw InputError("trace_streamline: steps must be in [2, " + std::to_string(kStrokePathPoints - 1) + "]");
  if (!(params.max_turn_degrees > 0.0f && params.max_turn_degrees <= 180.0f) ||
      !(params.max_bend_degrees > 0.0f && params.max_bend_degrees <= 180.0f))
    throw InputError("trace_streamline: max_turn_degrees and max_bend_degrees must be in (0, 180]");
  Streamline line;
  const float axis_length = glm::length(axis);
  const glm::vec2 u = axis_length > 1e-6f ? axis / axis_length : glm::vec2(1.0f, 0.0f);
  const float h = std::max(0.0f, length) / float(params.steps);
  const float to_radians = std::numbers::pi_v<float> / 180.0f;
  // A bend of 180° is no limit (a little below −1, so rounding never ends a side on it).
  const Limits limits{
      std::cos(params.max_turn_degrees * to_radians),
      params.max_bend_degrees >= 180.0f ? -1.5f : std::cos(params.max_bend_degrees * to_radians)};
  Side forward, backward;
  forward.position = backward.position = seed;
  forward.heading = forward.start = u;
  backward.heading = backward.start = -u;
  if (h > 0.0f && std::isfinite(h)) {
    const int half = params.steps / 2;
    int left = params.steps - advance(&forward, half, h, limits, field, stays);
    left -= advance(&backward, left, h, limits, field, stays);
    advance(&forward, left, h, limits, field, stays);
  }
  for (int k = backward.count - 1; k >= 0; --k) line.points[size_t(line.count++)] = backward.points[size_t(k)];
  line.seed_index = line.count;
  line.points[size_t(line.count++)] = seed;
  for (int k = 0; k < forward.count; ++k) line.points[size_t(line.count++)] = forward.points[size_t(k)];
  line.length = h * float(line.count - 1);
  return line;
}

glm::vec2 point_at_arc(const glm::vec2* points, int count, float s) {
  if (count <= 0) return glm::vec2(0.0f);
  for (int k = 0; k + 1 < count; ++k) {
    const float segment = glm::distance(points[k], points[k + 1]);
    if (s <= segment || k + 2 == count)
      return segment > 0.0f ? glm::mix(points[k], points[k + 1], std::clamp(s / segment, 0.0f, 1.0f))
                            : points[k];
    s -= segment;
  }
  return points[0];
}

}  // namespace relievo
