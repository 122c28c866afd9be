// Camera: a look-at perspective camera with OpenGL conventions, and auto-framing of a bounding sphere.
//
// Conventions (shared by the CPU rasterizer, the exporters and the GL viewer):
//   view space      right-handed, camera at the origin looking down -z, +y up;
//   clip space      glm::perspective (OpenGL: -w <= z <= w inside);
//   pixel space     x right, y DOWN, origin at the top-left corner of the canvas; pixel (i, j) covers
//                   [i, i+1) × [j, j+1) and has its centre at (i + 0.5, j + 0.5):
//                   pixel.x = (ndc.x * 0.5 + 0.5) * width, pixel.y = (0.5 - ndc.y * 0.5) * height.
//   window depth    ndc.z * 0.5 + 0.5 in [0, 1], smaller is closer (as glDepthRange(0, 1)).
//   view depth      distance along -z in view space (= clip w), camera units.
#pragma once

#include <glm/glm.hpp>

#include "mesh/mesh.h"

namespace relievo {

struct Camera {
  glm::vec3 eye{0.0f, 0.0f, 3.0f};    ///< camera position, model (world) space
  glm::vec3 target{0.0f};             ///< point looked at, model space
  glm::vec3 up{0.0f, 1.0f, 0.0f};     ///< approximate up direction (need not be orthogonal to the view)
  float fov_y_degrees = 35.0f;        ///< vertical field of view, degrees
  float near_plane = 0.1f;            ///< distance of the near clipping plane, > 0, camera units
  float far_plane = 100.0f;           ///< distance of the far clipping plane, > near_plane
  int width = 1024;                   ///< canvas width, pixels
  int height = 1024;                  ///< canvas height, pixels

  /// Model → view transform (glm::lookAt).
  glm::mat4 view() const;
  /// View → clip transform (glm::perspective with aspect width / height).
  glm::mat4 projection() const;
  /// projection() * view().
  glm::mat4 view_projection() const { return projection() * view(); }
  float aspect() const { return float(width) / float(height); }
  /// Focal length in pixels: height / (2 tan(fov_y / 2)). A view-space length L at view depth d
  /// parallel to the image plane spans L * focal_length_pixels() / d pixels.
  float focal_length_pixels() const;
  /// Model-space point → (pixel x, pixel y, view depth). The depth is negative behind the camera, where
  /// the pixel position is meaningless.
  glm::vec3 project(const glm::vec3& model_point) const;
};

/// How frame_bounding_sphere places the camera around a model.
struct FramingParams {
  float yaw_degrees = 30.0f;    ///< rotation of the camera about the model's +y axis; 0 looks from +z toward -z,
                                ///< positive yaws move the camera toward +x
  float pitch_degrees = 15.0f;  ///< elevation of the camera above the model's xz plane, in (-90, 90)
  float fov_y_degrees = 35.0f;  ///< vertical field of view, degrees, in (0, 180)
  int width = 1024;             ///< canvas width, pixels
  int height = 1024;            ///< canvas height, pixels
  float margin = 0.05f;         ///< fraction of the smaller half-extent left free around the sphere, in [0, 1)
};

/// A camera looking at the sphere's centre from the direction (yaw, pitch), at the distance where the
/// sphere's projected outline is a circle of radius (1 - margin) * min(width, height) / 2 pixels, centred
/// on the canvas. Near/far planes enclose the sphere with slack.
/// @throws InputError when the radius is zero, negative or not finite, or a parameter is out of range.
Camera frame_bounding_sphere(const BoundingSphere& sphere, const FramingParams& params = {});

/// The radius in pixels of the projected outline of a sphere of radius `radius` whose centre lies on the
/// optical axis at view distance `distance` (> radius): focal * radius / sqrt(distance² - radius²).
float projected_sphere_radius(float radius, float distance, float focal_length_pixels);

}  // namespace relievo
