#include "canvas/camera.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <string>

#include "core/error.h"

namespace relievo {

glm::mat4 Camera::view() const {
  return glm::lookAt(eye, target, up);
}

glm::mat4 Camera::projection() const {
  return glm::perspective(glm::radians(fov_y_degrees), aspect(), near_plane, far_plane);
}

float Camera::focal_length_pixels() const {
  return 0.5f * float(height) / std::tan(0.5f * glm::radians(fov_y_degrees));
}

glm::vec3 Camera::project(const glm::vec3& model_point) const {
  const glm::vec4 clip = view_projection() * glm::vec4(model_point, 1.0f);
  const float inv_w = 1.0f / clip.w;
  return {(clip.x * inv_w * 0.5f + 0.5f) * float(width), (0.5f - clip.y * inv_w * 0.5f) * float(height),
          clip.w};
}

float projected_sphere_radius(float radius, float distance, float focal_length_pixels) {
  return focal_length_pixels * radius / std::sqrt(distance * distance - radius * radius);
}

Camera frame_bounding_sphere(const BoundingSphere& sphere, const FramingParams& params) {
  const bool centre_finite =
      std::isfinite(sphere.center.x) && std::isfinite(sphere.center.y) && std::isfinite(sphere.center.z);
  if (!centre_finite || !std::isfinite(sphere.radius) || !(sphere.radius > 0.0f))
    throw InputError("the model's bounding sphere is degenerate (radius " + std::to_string(sphere.radius) +
                     "): nothing to frame");
  if (params.width <= 0 || params.height <= 0)
    throw InputError("canvas size must be positive, got " + std::to_string(params.width) + "x" +
                     std::to_string(params.height));
  if (!(params.fov_y_degrees > 0.0f && params.fov_y_degrees < 180.0f))
    throw InputError("field of view must lie in (0, 180) degrees, got " +
                     std::to_string(params.fov_y_degrees));
  if (!(params.pitch_degrees > -90.0f && params.pitch_degrees < 90.0f))
    throw InputError("pitch must lie in (-90, 90) degrees, got " + std::to_string(params.pitch_degrees));
  if (!std::isfinite(params.yaw_degrees)) throw InputError("yaw must be finite");
  if (!(params.margin >= 0.0f && params.margin < 1.0f))
    throw InputError("framing margin must lie in [0, 1), got " + std::to_string(params.margin));

  Camera camera;
  camera.width = params.width;
  camera.height = params.height;
  camera.fov_y_degrees = params.fov_y_degrees;
  // Distance at which the outline circle has the wanted pixel radius R: f r / sqrt(d² - r²) = R.
  const float focal = camera.focal_length_pixels();
  const float wanted = (1.0f - params.margin) * 0.5f * float(std::min(params.width, params.height));
  const float r = sphere.radius;
  const float distance = r * std::sqrt(1.0f + (focal / wanted) * (focal / wanted));
  const float yaw = glm::radians(params.yaw_degrees), pitch = glm::radians(params.pitch_degrees);
  const glm::vec3 direction(std::cos(pitch) * std::sin(yaw), std::sin(pitch),
                            std::cos(pitch) * std::cos(yaw));
  camera.target = sphere.center;
  camera.eye = sphere.center + distance * direction;
  camera.up = glm::vec3(0.0f, 1.0f, 0.0f);
  camera.near_plane = std::max(0.5f * (distance - r), 1e-4f * distance);
  camera.far_plane = distance + 2.0f * r;
  return camera;
}

}  // namespace relievo
