// The per-frame half of surface strokes: the orbit's cameras, the surface seeds a frame shows (projected,
// depth-tested against the frame's canvas, thinned to the screen sampler's spacing by walking the fixed
// priority order) and the fade of each from how long it has been shown.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "animate/surface_seeds.h"
#include "canvas/camera.h"
#include "canvas/canvas.h"
#include "strokes/poisson_sampler.h"

namespace relievo {

/// A camera orbit about the model's +y axis at a fixed pitch and distance (one framing for every frame,
/// so the model does not rescale between frames).
struct Orbit {
  float yaw_start = 0.0f;  ///< degrees, frame 0
  float yaw_end = 30.0f;   ///< degrees, the last frame
  int frames = 12;         ///< >= 1
  FramingParams framing;   ///< pitch, field of view, size and margin; its yaw is replaced per frame
};

/// Degrees of yaw of frame k: yaw_start + (yaw_end − yaw_start) · k / (frames − 1) (yaw_start with one
/// frame).
float orbit_yaw(const Orbit& orbit, int frame);

/// The camera of frame k: frame_bounding_sphere(sphere, framing at orbit_yaw(k)).
Camera orbit_camera(const BoundingSphere& sphere, const Orbit& orbit, int frame);

struct FrameSeedParams {
  /// Relative depth difference between a seed and the canvas depth at its pixel within which the seed is
  /// visible (the rest is hidden behind other surface).
  float depth_tolerance = 0.02f;
  /// Floor of the facing cosine in the foreshortening of a seed's spacing, in (0, 1]: near silhouettes
  /// a level counts as at most 1/sqrt(min_facing) times denser on screen than face on.
  float min_facing = 0.25f;
  /// A seed is shown when its spacing on screen is at least this times the sampler radius, > 0. A set of
  /// spacing s is sparser than the sampler's set of radius s (whose gap filling packs it closer), and 0.83
  /// brings the shown strokes to about make_strokes' count (measured on Spot, 384 to 1024 px).
  float spacing_scale = 0.83f;
};

/// The seeds a frame shows, in priority order.
struct FrameSeeds {
  std::vector<uint32_t> ids;         ///< surface seed ids, ascending (= priority order)
  std::vector<glm::vec2> positions;  ///< pixels: ids[i] projected
  std::vector<uint32_t> visible;     ///< every seed passing the depth test (before thinning), ascending
};

/// Projects every seed through `camera`; those facing it, inside the canvas, on a covered pixel of their
/// own object and within depth_tolerance of its depth are visible. A visible seed is shown when its
/// spacing seen on screen — spacing · focal / depth · sqrt(max(facing cosine, min_facing)) — is at least
/// spacing_scale · sample_radius(seed detail, sampler): the levels whose spacing the screen scale brings down
/// to the sampler's radius, so the shown seeds form a Poisson set of about the sampler's density, and a
/// change of scale adds or drops seeds of one level at a time, never re-samples. Each seed is decided on its
/// own (no seed's choice moves another's), which keeps the shown set stable from frame to frame.
/// Deterministic.
/// @throws InputError when the canvas's depth / object_id layers do not match the camera's size.
FrameSeeds select_frame_seeds(const SurfaceSeeds& seeds, const Camera& camera, const Canvas& canvas,
                              const SamplerParams& sampler, const FrameSeedParams& params = {});

/// The footprint scale of every seed of shown[frame] (in its order), in (0, 1]: a seed shown for n
/// consecutive frames up to and including this one fades in as min(n, fade_frames) / fade_frames, and
/// fades out alike over the frames to come; runs that reach the orbit's first or last frame count as
/// shown beyond it. shown[j] must hold frame j's sorted ids for every j within fade_frames of `frame`
/// (others may be empty). fade_frames >= 1 (1 = no fade).
std::vector<float> seed_fades(const std::vector<std::vector<uint32_t>>& shown, int frame, int fade_frames);

}  // namespace relievo
