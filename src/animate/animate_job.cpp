#include "animate/animate_job.h"

#include <algorithm>
#include <cstdio>
#include <numeric>
#include <optional>
#include <string>

#include "core/error.h"
#include "core/png.h"
#include "core/progress.h"
#include "core/report.h"
#include "core/shell.h"
#include "export/generate.h"
#include "mesh/load.h"
#include "pipeline/staged_folder.h"

namespace relievo {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string frame_name(int index) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%04d.png", index);
  return name;
}

// The share of `previous`'s shown seeds still visible in `frame` that `frame` shows too.
json kept_share(const FrameSeeds& previous, const FrameSeeds& frame) {
  size_t still_visible = 0, kept = 0;
  for (uint32_t id : previous.ids) {
    if (!std::binary_search(frame.visible.begin(), frame.visible.end(), id)) continue;
    ++still_visible;
    kept += std::binary_search(frame.ids.begin(), frame.ids.end(), id);
  }
  return still_visible ? json(double(kept) / double(still_visible)) : json(nullptr);
}

json frame_json(const AnimationFrame& frame, const FrameSeeds* previous) {
  size_t fading = 0;
  for (float fade : frame.fades) fading += fade < 1.0f;
  return {{"index", frame.index},
          {"file", frame_name(frame.index)},
          {"yaw", frame.yaw},
          {"camera",
           {{"eye", vec3_json(frame.camera.eye)},
            {"target", vec3_json(frame.camera.target)},
            {"up", vec3_json(frame.camera.up)},
            {"fov_y", frame.camera.fov_y_degrees}}},
          {"counts",
           {{"visible_seeds", frame.shown.visible.size()},
            {"strokes", frame.stroke_positions.size()},
            {"groups", frame.groups},
            {"meshes", frame.meshes},
            {"fading", fading},
            {"kept", previous ? kept_share(*previous, frame.shown) : json(nullptr)}}}};
}

json seeds_json(const SurfaceSeeds& seeds, const AnimateJob& job) {
  return {{"seeds", seeds.seeds.size()},
          {"candidates", seeds.report.candidates},
          {"per_level", seeds.report.per_level},
          {"file", job.seeds_file.empty() ? json(nullptr) : json(job.seeds_file.string())}};
}

void encode_video(const fs::path& ffmpeg, const fs::path& folder, int fps) {
  const std::string command = shell_quoted(ffmpeg.string()) + " -nostdin -loglevel error -y -framerate " +
                              std::to_string(fps) + " -i " +
                              shell_quoted((folder / "frame_%04d.png").string()) +
                              " -vf 'pad=ceil(iw/2)*2:ceil(ih/2)*2' -c:v libx264 -pix_fmt yuv420p " +
                              shell_quoted((folder / "animation.mp4").string());
  if (run_shell(command) != 0) throw IoError("animation.mp4", "ffmpeg failed to encode the frames");
}

std::vector<int> frames_of(const AnimateJob& job) {
  if (job.frame) {
    if (*job.frame < 0 || *job.frame >= job.params.orbit.frames)
      throw UsageError("--frame " + std::to_string(*job.frame) + " is outside the orbit's " +
                       std::to_string(job.params.orbit.frames) + " frames");
    return {*job.frame};
  }
  std::vector<int> frames(size_t(job.params.orbit.frames));
  std::iota(frames.begin(), frames.end(), 0);
  return frames;
}

// Renders the frames into `folder`; returns frames.json's "frames" in frame order.
json write_frames(const Mesh& model, const SurfaceSeeds& seeds, const AnimateParams& params,
                  const std::vector<int>& frames, const fs::path& folder, Progress& progress,
                  double* frame_ms) {
  std::vector<std::optional<AnimationFrame>> done(frames.size());
  size_t finished = 0;
  render_orbit_frames(model, seeds, params, frames, [&](AnimationFrame& frame) {
    write_png(folder / frame_name(frame.index), frame.preview);
    frame.preview = Image<Rgb8>{};
    const size_t slot = size_t(std::find(frames.begin(), frames.end(), frame.index) - frames.begin());
    *frame_ms += frame.ms;
    done[slot] = std::move(frame);
    progress.update(double(++finished) / double(frames.size()));
  });
  json list = json::array();
  for (size_t f = 0; f < frames.size(); ++f) {
    const bool follows = f > 0 && frames[f - 1] == frames[f] - 1;
    list.push_back(frame_json(*done[f], follows ? &done[f - 1]->shown : nullptr));
  }
  return list;
}

}  // namespace

AnimateJobResult animate(const AnimateJob& job) {
  if (job.folder.empty()) throw UsageError("the output folder must not be empty");
  fs::path ffmpeg;
  if (job.video && !job.seeds_only) {
    ffmpeg = find_program("ffmpeg");
    if (ffmpeg.empty())
      throw UsageError("--video needs ffmpeg on PATH (Debian package 'ffmpeg'; tools/setup installs it)");
  }
  if (job.fps < 1 || job.fps > 120) throw UsageError("the video frame rate must be in [1, 120]");
  check_params(job.params.job, "parameters");
  AnimateParams params = job.params;
  resolve_lengths(&params.job);
  resolve_palette(&params.job.palette);
  const std::vector<int> frames = frames_of(job);
  Progress progress("animate", progress_wanted(job.quiet));
  Stopwatch total, clock;
  json ms = json::object();

  progress.stage("load");
  const LoadedMesh loaded = load_mesh_warning(job.model, Verbosity{job.quiet});
  ms["load"] = clock.lap_ms();
  progress.stage("seeds");
  const SurfaceSeeds seeds =
      job.seeds_file.empty() ? orbit_surface_seeds(loaded.mesh, params) : read_surface_seeds(job.seeds_file);
  ms["seeds"] = clock.lap_ms();

  StagedFolder staged(job.folder);
  AnimateJobResult result;
  json& r = result.report;
  r["version"] = relievo_version();
  r["model"] = job.model.string();
  r["style"] = std::string(style_name(params.job.style));
  r["seed"] = params.job.seed;
  r["size"] = params.job.canvas.width;
  r["surface_seeds"] = seeds_json(seeds, job);
  std::vector<std::string> names;
  if (job.seeds_only) {
    write_surface_seeds(staged.path() / "seeds.json", seeds);
    names.push_back("seeds.json");
  } else {
    progress.stage("frames");
    double frame_ms = 0.0;
    const json list = write_frames(loaded.mesh, seeds, params, frames, staged.path(), progress, &frame_ms);
    ms["frames"] = clock.lap_ms();
    ms["per_frame_mean"] = frame_ms / double(frames.size());
    for (int k : frames) names.push_back(frame_name(k));
    if (job.video) {
      progress.stage("video");
      encode_video(ffmpeg, staged.path(), job.fps);
      ms["video"] = clock.lap_ms();
      names.push_back("animation.mp4");
    }
    const Orbit& orbit = params.orbit;
    r["orbit"] = {{"yaw_start", orbit.yaw_start},
                  {"yaw_end", orbit.yaw_end},
                  {"frames", orbit.frames},
                  {"pitch", orbit.framing.pitch_degrees}};
    r["fade_frames"] = params.fade_frames;
    r["video"] = job.video ? json("animation.mp4") : json(nullptr);
    r["workers"] = params.workers;
    r["parameters"] = params_to_json(params.job);
    json frames_file = r;
    frames_file["frames"] = list;
    write_json(staged.path() / "frames.json", frames_file);
    names.push_back("frames.json");
  }
  ms["total"] = total.elapsed_ms();
  r["timings_ms"] = ms;
  names.push_back("report.json");
  r["files"] = names;
  write_json(staged.path() / "report.json", r);
  progress.finish();
  staged.publish();
  for (const std::string& name : names) result.files.push_back(staged.final_path(name));
  return result;
}

}  // namespace relievo
