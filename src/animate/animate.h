// Orbit animations whose strokes live on the surface. The seeds are sampled once on the mesh
// (surface_seeds.h); each frame renders its canvas, shows the seeds that pass the depth test, thinned to
// the screen sampler's spacing along their fixed priority order (frame_seeds.h), fades those entering or
// leaving the view, and runs the rest of the pipeline (strokes → meshes → albedo → compose → bake, the
// relief styles on their form base) on their strokes, ending in the relit preview. Frames are independent
// once the seeds exist (a frame needs only the shown seeds of its fade window), so they run in parallel.
#pragma once

#include <functional>
#include <glm/glm.hpp>
#include <vector>

#include "animate/frame_seeds.h"
#include "animate/surface_seeds.h"
#include "core/image.h"
#include "core/srgb.h"
#include "export/generate_params.h"
#include "mesh/mesh.h"

namespace relievo {

struct AnimateParams {
  GenerateParams job;         ///< style, seed, size (canvas.width) and every stage's parameters, lengths
                              ///< resolved (resolve_lengths)
  Orbit orbit;                ///< yaws, frame count, pitch; its framing size is the canvas's
  int fade_frames = 4;        ///< frames a stroke takes to fade in or out, >= 1 (1 = none)
  float seed_spacing = 0.6f;  ///< surface seed spacing as a fraction of the screen sampler radii at the
                              ///< nearest the surface comes to the camera, in (0, 1]
  FrameSeedParams frame_seeds;
  unsigned workers = 2;  ///< frames rendered at once; 0 = one per hardware thread
};

/// One rendered frame.
struct AnimationFrame {
  int index = 0;
  float yaw = 0.0f;  ///< degrees
  Camera camera;
  FrameSeeds shown;                         ///< the seeds shown (ids, projected positions) and visible
  std::vector<float> fades;                 ///< footprint scale of each shown seed
  std::vector<glm::vec2> stroke_positions;  ///< strokes' positions, pixels, in the order of shown.ids
  size_t groups = 0, meshes = 0;
  Image<Rgb8> preview;  ///< the relit preview (sRGB, the maps' size)
  double ms = 0.0;      ///< wall time of the frame's pipeline and preview
};

/// The surface seeds of an orbit: sample_surface_seeds with radii from seed_radii_for_camera (the job's
/// sampler radii, the orbit's camera distance less the bounding radius, its focal length), seeded by the
/// job's seed. @throws InputError for a bad mesh or parameters.
SurfaceSeeds orbit_surface_seeds(const Mesh& model, const AnimateParams& params);

/// Renders frames `frames` (indices into the orbit) with the given seeds, `params.workers` at a time,
/// calling `on_frame` with each finished frame (from a worker thread, one call at a time; it may move
/// the preview out). While it runs, the process's default stage thread count (set_default_thread_count)
/// is the hardware's threads shared among the workers; it is restored after. Deterministic: the frames
/// do not depend on which others are rendered nor on the worker count. @throws InputError for an index
/// outside the orbit or bad parameters; errors of the stages.
void render_orbit_frames(const Mesh& model, const SurfaceSeeds& seeds, const AnimateParams& params,
                         const std::vector<int>& frames,
                         const std::function<void(AnimationFrame&)>& on_frame);

/// The relit preview of baked maps as `relievo generate` renders preview.png.
Image<Rgb8> relit_preview(const ReliefMaps& maps, const GenerateParams& params);

}  // namespace relievo
