// Camera conventions and auto-framing.
#include "canvas/camera.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/error.h"

namespace relievo {
namespace {

TEST(Camera, TargetProjectsToTheCanvasCentre) {
  Camera camera;
  camera.eye = {1, 2, 5};
  camera.target = {0.5f, -0.5f, 0.25f};
  camera.width = 300;
  camera.height = 200;
  const glm::vec3 p = camera.project(camera.target);
  EXPECT_NEAR(p.x, 150.0f, 1e-3f);
  EXPECT_NEAR(p.y, 100.0f, 1e-3f);
  EXPECT_NEAR(p.z, glm::length(camera.eye - camera.target), 1e-4f);
}

TEST(Camera, PixelYPointsDownAndFocalLengthMatchesTheProjection) {
  Camera camera;  // at +z looking at the origin, y up
  camera.width = camera.height = 512;
  const glm::vec3 above = camera.project({0, 0.5f, 0});
  const glm::vec3 right = camera.project({0.5f, 0, 0});
  EXPECT_LT(above.y, 256.0f);
  EXPECT_GT(right.x, 256.0f);
  // A length L parallel to the image plane at depth d spans L f / d pixels.
  EXPECT_NEAR(256.0f - above.y, 0.5f * camera.focal_length_pixels() / 3.0f, 1e-2f);
}

TEST(Camera, FramingFitsTheSphereWithTheMargin) {
  BoundingSphere sphere{{1, 2, 3}, 2.5f};
  FramingParams params;
  params.width = 640;
  params.height = 480;
  params.margin = 0.1f;
  const Camera camera = frame_bounding_sphere(sphere, params);
  const float d = glm::length(camera.eye - camera.target);
  EXPECT_NEAR(projected_sphere_radius(sphere.radius, d, camera.focal_length_pixels()), 0.9f * 240.0f, 1e-2f);
  EXPECT_LT(camera.near_plane, d - sphere.radius);
  EXPECT_GT(camera.far_plane, d + sphere.radius);
  // Yaw 30°, pitch 15°: the camera is up, toward +x and +z.
  const glm::vec3 dir = glm::normalize(camera.eye - camera.target);
  EXPECT_NEAR(dir.y, std::sin(15.0f * std::numbers::pi_v<float> / 180.0f), 1e-5f);
  EXPECT_GT(dir.x, 0.0f);
  EXPECT_GT(dir.z, 0.0f);
  // The outline touches the wanted circle: a point of the sphere perpendicular to the view at the
  // tangent distance projects at that radius.
  const glm::vec3 p = camera.project(sphere.center);
  EXPECT_NEAR(p.x, 320.0f, 1e-3f);
  EXPECT_NEAR(p.y, 240.0f, 1e-3f);
}

TEST(Camera, DegenerateSphereOrParametersAreInputErrors) {
  EXPECT_THROW(frame_bounding_sphere(BoundingSphere{{0, 0, 0}, 0.0f}), InputError);
  EXPECT_THROW(frame_bounding_sphere(BoundingSphere{{0, 0, 0}, std::nanf("")}), InputError);
  FramingParams bad;
  bad.pitch_degrees = 90.0f;
  EXPECT_THROW(frame_bounding_sphere(BoundingSphere{{0, 0, 0}, 1.0f}, bad), InputError);
  bad = FramingParams{};
  bad.width = 0;
  EXPECT_THROW(frame_bounding_sphere(BoundingSphere{{0, 0, 0}, 1.0f}, bad), InputError);
}

}  // namespace
}  // namespace relievo
