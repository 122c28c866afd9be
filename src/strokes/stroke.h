// Seeds, strokes and groups: the plain data passed from the stroke stages to the relief stages.
// Pixel units, origin top-left, y down.
#pragma once

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <vector>

namespace relievo {

/// A Poisson-disk sample on the canvas.
struct Seed {
  glm::vec2 position{0.0f};  ///< pixels
  float radius = 0.0f;       ///< the disk radius r(x) at the sample, pixels
  float detail = 0.0f;       ///< canvas detail at the sample, [0, 1]
};

/// Points a stroke's centre line holds at most (a streamline of up to eight steps).
inline constexpr int kStrokePathPoints = 9;

/// A painterly stroke: a footprint of length_px × width_px about position, along its centre line.
/// The centre line is `path` (path_points ≥ 2: a curve that follows the direction field, of arc length
/// length_px − width_px, from the stroke's start to its end) or, when path_points = 0, the straight
/// segment of that length centred on position along direction.
struct Stroke {
  glm::vec2 position{0.0f};       ///< pixels
  glm::vec2 direction{1.0f, 0.0f};///< unit direction of the long axis
  float length = 1.0f;            ///< relative length in [0.5, 1]
  float width = 0.0f;             ///< relative width, 1 - length
  float size = 1.0f;              ///< pixels; the footprint is length·size by width·size
  float weight = 0.0f;            ///< 1 / (ε + distance to the nearest silhouette)
  glm::vec3 color{0.0f};          ///< linear RGB sampled from the canvas
  int32_t object = 0;             ///< canvas object id the stroke lies on
  float detail = 0.0f;            ///< canvas detail at the stroke, [0, 1]
  float depth = 0.0f;             ///< canvas depth at the seed (view-space distance; larger = farther)
  uint32_t key = 0;               ///< per-stroke random key (colour jitter, bristle layout), from the seed
  uint8_t path_points = 0;        ///< points in path; 0 = straight
  std::array<glm::vec2, kStrokePathPoints> path{};  ///< pixels: the centre line, start to end

  float length_px() const { return length * size; }
  float width_px() const { return width * size; }
};

/// Strokes merged into one volumetric stroke.
struct Group {
  std::vector<uint32_t> strokes;  ///< indices into the stroke list, in merge order
  glm::vec3 mean_color{0.0f};     ///< linear RGB
  glm::vec2 direction{1.0f, 0.0f};///< unit mean direction
  int32_t object = 0;
  float weight = 0.0f;            ///< the heaviest member's weight (painter's order key)
  float depth = 0.0f;             ///< the members' mean canvas depth
  int32_t layer = 0;              ///< depth layer: 0 = farthest; nearer layers are painted over farther ones
};

}  // namespace relievo
