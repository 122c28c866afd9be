// animate: the job of `relievo animate` — load the model, sample (or read) its surface seeds, render the
// orbit's frames (animate.h) and write them into one folder, all or nothing (pipeline/staged_folder.h).
//
// Files (in `folder`): frame_0000.png … (the relit preview of each frame), frames.json, report.json
// (written last); with seeds_only seeds.json and report.json only; animation.mp4 with video (ffmpeg, H.264).
//
// frames.json: {"version", "model", "style", "seed", "size", "surface_seeds": {"seeds", "candidates",
//   "per_level", "file"}, "orbit": {"yaw_start", "yaw_end", "frames", "pitch"}, "fade_frames",
//   "video": "animation.mp4" | null, "workers", "parameters": params_to_json(job),
//   "frames": [{"index", "file", "yaw", "camera": {"eye", "target", "up", "fov_y"},
//               "counts": {"visible_seeds", "strokes", "groups", "meshes", "fading", "kept"}}]}
// "kept" is the share of the previous frame's shown seeds still visible in this one that are shown again
// (null for the orbit's first frame or a single --frame). report.json: the same without "frames", with
// "timings_ms": {"load", "seeds", "frames", "per_frame_mean", "video", "total"} and "files" (so `relievo
// batch` sees a finished job); only "timings_ms" varies between runs of the same input and parameters.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "animate/animate.h"

namespace relievo {

struct AnimateJob {
  std::filesystem::path model;
  std::filesystem::path folder;
  AnimateParams params;              ///< params.job as from style_preset / --config, lengths not yet resolved
  std::optional<int> frame;          ///< render this frame of the orbit only (a batch job's share)
  std::filesystem::path seeds_file;  ///< read the surface seeds from this seeds.json instead of sampling
  bool seeds_only = false;           ///< write seeds.json and stop
  bool video = false;                ///< also encode animation.mp4 with ffmpeg
  int fps = 24;                      ///< video frame rate, [1, 120]
  bool quiet = false;                ///< no progress or warnings
};

struct AnimateJobResult {
  nlohmann::json report;                     ///< frames.json (or, with seeds_only, the seeds' summary)
  std::vector<std::filesystem::path> files;  ///< every file published
};

/// Runs the job. @throws UsageError when video is asked for and no ffmpeg is on PATH (checked before any
/// work), for an empty folder or a frame outside the orbit; InputError for a bad model, seeds file or
/// parameters; IoError when ffmpeg fails or a file cannot be written (nothing is published then).
AnimateJobResult animate(const AnimateJob& job);

}  // namespace relievo
