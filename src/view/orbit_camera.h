// OrbitCamera: a camera circling a target point, with a perspective or orthographic projection, and the
// pick ray through a pixel. Angles in radians. At yaw = pitch = 0 the eye is on +z looking down -z with +x
// to the right and +y up: the front view of a y-up model and, exactly, the top view of the z-up relief.
// Yaw turns about +y, pitch > 0 looks from above (+y side).
#pragma once

#include <glm/glm.hpp>

namespace relievo::view {

struct Ray {
  glm::vec3 origin{0.0f};
  glm::vec3 direction{0.0f, 0.0f, -1.0f};  ///< unit
};

struct OrbitCamera {
  glm::vec3 target{0.0f};
  float distance = 3.0f;  ///< eye to target, world units
  float yaw = 0.0f;       ///< about +y
  float pitch = 0.0f;     ///< elevation, clamped to ±89°
  float fov_y = 0.6109f;  ///< vertical field of view (35°)
  bool orthographic = false;
  float ortho_half_height = 1.0f;  ///< orthographic: half the visible height, world units

  /// Frames a sphere: perspective eye at the distance where the sphere fills `fill` of the view height.
  static OrbitCamera framing(glm::vec3 center, float radius, float fill = 0.85f);

  glm::vec3 eye() const;
  glm::mat4 view() const;
  glm::mat4 projection(float aspect) const;
  float near_plane() const;
  float far_plane() const;

  /// Turns by a drag of `pixels` in a viewport `viewport_height` pixels high (half a turn per height).
  void orbit(glm::vec2 pixels, float viewport_height);
  /// Moves toward (steps > 0) or away from the target by 10 % per step.
  void zoom(float steps);

  /// The ray through pixel `pixel` (origin top-left) of a viewport of `viewport` pixels.
  Ray ray(glm::vec2 pixel, glm::vec2 viewport) const;
};

}  // namespace relievo::view
