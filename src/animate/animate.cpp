#include "animate/animate.h"

#include <algorithm>
#include <mutex>
#include <string>
#include <thread>

#include "core/error.h"
#include "core/parallel.h"
#include "core/report.h"
#include "pipeline/pipeline.h"
#include "render/preview.h"

namespace relievo {

namespace {

Orbit sized_orbit(const AnimateParams& params) {
  Orbit orbit = params.orbit;
  orbit.framing.width = params.job.canvas.width;
  orbit.framing.height = params.job.canvas.height > 0 ? params.job.canvas.height : params.job.canvas.width;
  return orbit;
}

void check(const AnimateParams& params) {
  if (params.orbit.frames < 1) throw InputError("animate", "the orbit needs at least one frame");
  if (params.fade_frames < 1) throw InputError("animate", "fade frames must be at least 1");
  if (!(params.seed_spacing > 0.0f && params.seed_spacing <= 1.0f))
    throw InputError("animate", "the seed spacing must be in (0, 1]");
}

// The frames whose shown seeds the fades of `frames` read: each within fade_frames − 1 of one of them.
std::vector<int> fade_window(const std::vector<int>& frames, int frame_count, int fade_frames) {
  std::vector<uint8_t> needed(size_t(frame_count), 0);
  for (int k : frames)
    for (int j = std::max(0, k - fade_frames + 1); j <= std::min(frame_count - 1, k + fade_frames - 1); ++j)
      needed[size_t(j)] = 1;
  std::vector<int> window;
  for (int j = 0; j < frame_count; ++j)
    if (needed[size_t(j)]) window.push_back(j);
  return window;
}

// The strokes of a frame's shown seeds, faded.
KeyedSeeds keyed_seeds(const SurfaceSeeds& seeds, const FrameSeeds& shown, const std::vector<float>& fades,
                       const SamplerParams& sampler) {
  KeyedSeeds keyed;
  for (size_t i = 0; i < shown.ids.size(); ++i) {
    const SurfaceSeed& s = seeds.seeds[shown.ids[i]];
    keyed.seeds.push_back({shown.positions[i], sample_radius(s.detail, sampler), s.detail});
  }
  keyed.ids = shown.ids;
  keyed.scales = fades;
  return keyed;
}

// Runs `body` over `count` items on `workers` threads, the stages inside each running on an equal share of
// the hardware's threads (restored after).
template <class Body>
void over_workers(size_t count, unsigned workers, Body&& body) {
  const unsigned hardware = std::max(1u, std::thread::hardware_concurrency());
  if (workers == 0) workers = hardware;
  workers = unsigned(std::min<size_t>(workers, std::max<size_t>(count, 1)));
  const unsigned before = parallel_detail::default_threads.load();  // what set_default_thread_count set
  set_default_thread_count(std::max(1u, hardware / workers));
  try {
    parallel_for(count, workers, body);
  } catch (...) {
    set_default_thread_count(before);
    throw;
  }
  set_default_thread_count(before);
}

}  // namespace

SurfaceSeeds orbit_surface_seeds(const Mesh& model, const AnimateParams& params) {
  check(params);
  const BoundingSphere sphere = bounding_sphere(model);
  const Orbit orbit = sized_orbit(params);
  const Camera camera = orbit_camera(sphere, orbit, 0);
  const float nearest = std::max(glm::length(camera.eye - sphere.center) - sphere.radius, 1e-6f);
  const SamplerParams& sampler = params.job.strokes.sampler;
  const SurfaceSeedParams radii = seed_radii_for_camera(sampler.r_min, sampler.r_max, nearest,
                                                        camera.focal_length_pixels(), params.seed_spacing);
  return sample_surface_seeds(model, radii, params.job.seed);
}

Image<Rgb8> relit_preview(const ReliefMaps& maps, const GenerateParams& params) {
  PreviewParams frame = params.preview;
  frame.light = light_from_offset(params.light_offset, maps.aspect);
  return render_preview(maps, params.material.shading, frame).image;
}

void render_orbit_frames(const Mesh& model, const SurfaceSeeds& seeds, const AnimateParams& params,
                         const std::vector<int>& frames,
                         const std::function<void(AnimationFrame&)>& on_frame) {
  check(params);
  const Orbit orbit = sized_orbit(params);
  for (int k : frames)
    if (k < 0 || k >= orbit.frames)
      throw InputError("animate", "frame " + std::to_string(k) + " is outside the orbit's " +
                                      std::to_string(orbit.frames) + " frames");
  const BoundingSphere sphere = bounding_sphere(model);
  const SamplerParams& sampler = params.job.strokes.sampler;

  // Pass 1: the shown seeds of every frame a fade reads (a canvas each; only ids and positions are kept).
  const std::vector<int> window = fade_window(frames, orbit.frames, params.fade_frames);
  std::vector<FrameSeeds> shown(size_t(orbit.frames));
  std::vector<std::vector<uint32_t>> shown_ids(size_t(orbit.frames));
  over_workers(window.size(), params.workers, [&](size_t w) {
    const int j = window[w];
    CanvasParams canvas = params.job.canvas;
    canvas.camera = orbit_camera(sphere, orbit, j);
    const CanvasResult rendered = render_canvas(model, canvas);
    shown[size_t(j)] =
        select_frame_seeds(seeds, rendered.camera, rendered.canvas, sampler, params.frame_seeds);
    shown_ids[size_t(j)] = shown[size_t(j)].ids;
  });

  // Pass 2: each frame's pipeline on its faded surface strokes, and its preview.
  std::mutex sink;
  over_workers(frames.size(), params.workers, [&](size_t f) {
    Stopwatch clock;
    AnimationFrame frame;
    frame.index = frames[f];
    frame.yaw = orbit_yaw(orbit, frame.index);
    frame.camera = orbit_camera(sphere, orbit, frame.index);
    frame.shown = shown[size_t(frame.index)];
    frame.fades = seed_fades(shown_ids, frame.index, params.fade_frames);
    GenerateParams job = params.job;
    job.canvas.camera = frame.camera;
    PipelineOptions options;
    options.stroke_source = [&](const Canvas& canvas) {
      return strokes_from_seeds(canvas, keyed_seeds(seeds, frame.shown, frame.fades, sampler), job.strokes,
                                job.seed);
    };
    const PipelineResult run = run_pipeline(model, job, options);
    for (const Stroke& s : run.strokes.strokes) frame.stroke_positions.push_back(s.position);
    frame.groups = run.strokes.groups.size();
    frame.meshes = run.relief.meshes.size();
    frame.preview = relit_preview(run.maps, job);
    frame.ms = clock.lap_ms();
    std::lock_guard lock(sink);
    on_frame(frame);
  });
}

}  // namespace relievo
