// Session: what it reports — the panel's read-only figures and, after automated runs, the screenshots
// and the frame-time JSON.
#include <algorithm>
#include <nlohmann/json.hpp>

#include "core/png.h"
#include "core/report.h"
#include "view/session.h"

namespace relievo::view {

PanelInfo Session::panel_info() const {
  PanelInfo info;
  info.frame_ms = times_.median_ms();
  info.renderer = window_.renderer();
  info.has_model = model_renderer_.ready();
  info.has_relief = relief_renderer_.ready();
  info.has_meshes = mesh_renderer_.ready();
  info.has_strokes = stroke_renderer_.ready();
  info.has_lineart = lineart_renderer_.ready();
  info.has_lic = lineart_renderer_.has_lic();
  info.lineart_regions = lineart_editor_.segmentation().regions.size();
  info.segments_edited = lineart_editor_.edited();
  info.model_triangles = scene_.model.face_count();
  info.smoothed_positions = model_renderer_.smoothed_positions();
  info.stroke_meshes = scene_.stroke_meshes.size();
  info.mesh_triangles = mesh_renderer_.triangle_count();
  info.strokes = scene_.strokes.size();
  info.regenerating = worker_.busy();
  info.progress = worker_.progress().fraction();
  info.stage = worker_.progress().stage_name();
  info.message = message_;
  return info;
}

void Session::write_outputs() const {
  if (options_.screenshot.empty() && options_.stats.empty() && options_.window_screenshot.empty()) return;
  if (!options_.screenshot.empty()) write_png(options_.screenshot, target_.read_rgb());
  if (!options_.window_screenshot.empty()) write_png(options_.window_screenshot, window_capture_);
  std::filesystem::path stats = options_.stats;
  if (stats.empty())
    stats =
        std::filesystem::path(options_.screenshot.empty() ? options_.window_screenshot : options_.screenshot)
            .replace_extension(".json");
  nlohmann::json j;
  j["input"] = options_.input.string();
  j["mode"] = state_.side_by_side ? "side-by-side" : mode_name(state_.mode);
  j["size"] = {target_.size().x, target_.size().y};
  j["frames"] = times_.ms.size();
  j["frame_ms"] = {{"median", times_.median_ms()},
                   {"min", times_.ms.empty() ? 0.0 : *std::min_element(times_.ms.begin(), times_.ms.end())},
                   {"max", times_.ms.empty() ? 0.0 : *std::max_element(times_.ms.begin(), times_.ms.end())},
                   {"all", times_.ms}};
  j["fps_median"] = times_.median_ms() > 0.0 ? 1000.0 / times_.median_ms() : 0.0;
  j["cpu_ms_median"] = times_.median_cpu_ms();  // all threads; / cores ≈ wall time on an idle machine
  j["renderer"] = window_.renderer();
  j["shaders"] = shader_directory_.empty() ? std::string("embedded") : shader_directory_.string();
  j["light"] = {state_.relief.light.x, state_.relief.light.y, state_.relief.light.z};
  j["moving_light"] = options_.moving_light;
  j["shadow_passes"] = {{"full", relief_renderer_.shadow_passes()},
                        {"coarse", relief_renderer_.coarse_shadow_passes()}};
  const auto pass_times = [](const FrameTimes& t) {
    return nlohmann::json{{"median", t.median_ms()}, {"cpu_median", t.median_cpu_ms()}, {"all", t.ms}};
  };
  j["shadow_pass_ms"] = {{"full", pass_times(relief_renderer_.shadow_pass_times())},
                         {"coarse", pass_times(relief_renderer_.coarse_shadow_pass_times())}};
  j["regenerate_ms"] = {{"pipeline", regenerate_timing_.pipeline_ms},
                        {"upload", regenerate_timing_.upload_ms},
                        {"first_frame", regenerate_timing_.first_frame_ms}};
  if (!warm_regenerates_.empty()) {
    std::vector<double> pipeline, upload, first;
    for (const RegenerateTiming& t : warm_regenerates_) {
      pipeline.push_back(t.pipeline_ms);
      upload.push_back(t.upload_ms);
      first.push_back(t.first_frame_ms);
    }
    j["warm_regenerate_ms"] = {{"runs", warm_regenerates_.size()},
                               {"pipeline_median", median(pipeline)},
                               {"upload_median", median(upload)},
                               {"first_frame_median", median(first)}};
  }
  j["model_triangles"] = scene_.model.face_count();
  j["stroke_meshes"] = scene_.stroke_meshes.size();
  j["strokes"] = scene_.strokes.size();
  if (lineart_editor_.ready())
    j["lineart"] = {{"regions", lineart_editor_.segmentation().regions.size()},
                    {"edited", lineart_editor_.edited()},
                    {"message", lineart_editor_.message()}};
  write_json(stats, j);
}

}  // namespace relievo::view
