#include "animate/frame_seeds.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"

namespace relievo {

float orbit_yaw(const Orbit& orbit, int frame) {
  if (orbit.frames <= 1) return orbit.yaw_start;
  return orbit.yaw_start + (orbit.yaw_end - orbit.yaw_start) * float(frame) / float(orbit.frames - 1);
}

Camera orbit_camera(const BoundingSphere& sphere, const Orbit& orbit, int frame) {
  FramingParams framing = orbit.framing;
  framing.yaw_degrees = orbit_yaw(orbit, frame);
  return frame_bounding_sphere(sphere, framing);
}

namespace {

// Whether the seed faces the camera and is the surface its pixel shows; its projection and facing cosine.
bool visible(const SurfaceSeed& s, const Camera& camera, const Canvas& canvas, float tolerance,
             glm::vec3* projected, float* facing) {
  const glm::vec3 to_eye = camera.eye - s.position;
  const float cosine = glm::dot(s.normal, to_eye);
  if (!(cosine > 0.0f)) return false;
  *facing = cosine / glm::length(to_eye);
  const glm::vec3 p = camera.project(s.position);
  if (!(p.z > 0.0f) || !(p.x >= 0.0f) || !(p.y >= 0.0f) || !(p.x < float(canvas.width)) ||
      !(p.y < float(canvas.height)))
    return false;
  const int x = int(p.x), y = int(p.y);
  if (canvas.object_id(x, y) != int32_t(s.object)) return false;
  if (!(std::abs(canvas.depth(x, y) - p.z) <= tolerance * p.z)) return false;
  *projected = p;
  return true;
}

}  // namespace

FrameSeeds select_frame_seeds(const SurfaceSeeds& seeds, const Camera& camera, const Canvas& canvas,
                              const SamplerParams& sampler, const FrameSeedParams& params) {
  if (canvas.width != camera.width || canvas.height != camera.height || canvas.depth.width != canvas.width ||
      canvas.depth.height != canvas.height || canvas.object_id.width != canvas.width ||
      canvas.object_id.height != canvas.height)
    throw InputError("frame seeds", "the canvas depth and object_id layers must be " +
                                        std::to_string(camera.width) + "x" + std::to_string(camera.height));
  if (!(params.spacing_scale > 0.0f) || !(params.min_facing > 0.0f && params.min_facing <= 1.0f))
    throw InputError("frame seeds", "spacing_scale must be > 0 and min_facing in (0, 1]");
  FrameSeeds frame;
  const float focal = camera.focal_length_pixels();
  for (uint32_t id = 0; id < seeds.seeds.size(); ++id) {
    const SurfaceSeed& s = seeds.seeds[id];
    glm::vec3 p;
    float facing = 0.0f;
    if (!visible(s, camera, canvas, params.depth_tolerance, &p, &facing)) continue;
    frame.visible.push_back(id);
    // The level's spacing on screen: shrunk by the distance and, across the view, by the surface's tilt
    // (the square root of the facing cosine: the area-mean shrink of a disk).
    const float on_screen = s.spacing * focal / p.z * std::sqrt(std::max(facing, params.min_facing));
    if (on_screen < params.spacing_scale * sample_radius(s.detail, sampler)) continue;
    frame.ids.push_back(id);
    frame.positions.push_back({p.x, p.y});
  }
  return frame;
}

namespace {

bool shown_in(const std::vector<std::vector<uint32_t>>& shown, int frame, uint32_t id) {
  const std::vector<uint32_t>& ids = shown[size_t(frame)];
  return std::binary_search(ids.begin(), ids.end(), id);
}

// Consecutive frames from `frame` (included) stepping by `step` that show `id`, capped at `cap`; a run
// that leaves the orbit counts as `cap`.
int run_length(const std::vector<std::vector<uint32_t>>& shown, int frame, int step, uint32_t id, int cap) {
  int n = 1;
  for (int j = frame + step; n < cap; j += step, ++n) {
    if (j < 0 || j >= int(shown.size())) return cap;
    if (!shown_in(shown, j, id)) break;
  }
  return n;
}

}  // namespace

std::vector<float> seed_fades(const std::vector<std::vector<uint32_t>>& shown, int frame, int fade_frames) {
  if (fade_frames < 1) throw InputError("fade frames", "must be at least 1");
  std::vector<float> fades;
  fades.reserve(shown[size_t(frame)].size());
  for (uint32_t id : shown[size_t(frame)]) {
    const int in = run_length(shown, frame, -1, id, fade_frames);
    const int out = run_length(shown, frame, +1, id, fade_frames);
    fades.push_back(float(std::min(in, out)) / float(fade_frames));
  }
  return fades;
}

}  // namespace relievo
