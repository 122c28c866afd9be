#include "view/orbit_camera.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace relievo::view {

namespace {
constexpr float kMaxPitch = 1.5533f;  // 89°
}  // namespace

OrbitCamera OrbitCamera::framing(glm::vec3 center, float radius, float fill) {
  OrbitCamera camera;
  camera.target = center;
  const float r = std::max(radius, 1e-6f);
  camera.distance = r / (std::sin(camera.fov_y * 0.5f) * std::max(fill, 0.05f));
  camera.ortho_half_height = r / std::max(fill, 0.05f);
  return camera;
}

glm::mat4 OrbitCamera::view() const {
  glm::mat4 m = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.0f, -distance));
  m = glm::rotate(m, std::clamp(pitch, -kMaxPitch, kMaxPitch), glm::vec3(1, 0, 0));
  m = glm::rotate(m, -yaw, glm::vec3(0, 1, 0));
  return glm::translate(m, -target);
}

glm::vec3 OrbitCamera::eye() const {
  return glm::vec3(glm::inverse(view()) * glm::vec4(0, 0, 0, 1));
}

float OrbitCamera::near_plane() const {
  return std::max(distance * 0.01f, 1e-4f);
}
float OrbitCamera::far_plane() const {
  return distance * 10.0f + 1.0f;
}

glm::mat4 OrbitCamera::projection(float aspect) const {
  if (orthographic) {
    const float h = ortho_half_height, w = h * aspect;
    return glm::ortho(-w, w, -h, h, near_plane(), far_plane());
  }
  return glm::perspective(fov_y, aspect, near_plane(), far_plane());
}

void OrbitCamera::orbit(glm::vec2 pixels, float viewport_height) {
  const float radians_per_pixel = 3.14159265f / std::max(viewport_height, 1.0f);
  yaw -= pixels.x * radians_per_pixel;
  pitch = std::clamp(pitch + pixels.y * radians_per_pixel, -kMaxPitch, kMaxPitch);
}

void OrbitCamera::zoom(float steps) {
  const float factor = std::pow(0.9f, steps);
  distance *= factor;
  ortho_half_height *= factor;
}

Ray OrbitCamera::ray(glm::vec2 pixel, glm::vec2 viewport) const {
  const glm::vec2 ndc(2.0f * pixel.x / viewport.x - 1.0f, 1.0f - 2.0f * pixel.y / viewport.y);
  const glm::mat4 inverse = glm::inverse(projection(viewport.x / viewport.y) * view());
  glm::vec4 near_point = inverse * glm::vec4(ndc, -1.0f, 1.0f);
  glm::vec4 far_point = inverse * glm::vec4(ndc, 1.0f, 1.0f);
  near_point /= near_point.w;
  far_point /= far_point.w;
  return {glm::vec3(near_point), glm::normalize(glm::vec3(far_point - near_point))};
}

}  // namespace relievo::view
