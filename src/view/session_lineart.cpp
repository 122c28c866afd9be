// Session: the line-art mode — its runs on the regenerate worker, the editing gestures on the drawing
// (interactive and scripted by --mouse), the overlay and saving segments.json.
#include <bit>
#include <exception>

#include "core/error.h"
#include "core/report.h"
#include "view/canvas_fit.h"
#include "view/session.h"

namespace relievo::view {

namespace {

// The cursor relative to a pane, origin top-left (the cursor's origin is the window's top-left, the
// pane's origin its bottom-left, as GL has it).
glm::vec2 pane_local(glm::vec2 cursor, glm::ivec2 origin, glm::ivec2 size, int window_height) {
  return {cursor.x - float(origin.x), cursor.y - float(window_height - (origin.y + size.y))};
}

}  // namespace

void Session::adopt_lineart(LineartScene scene) {
  lineart_renderer_.set_images(scene.drawing, scene.lic);
  if (lineart_editor_.ready() && lineart_editor_.revision() != lineart_requested_revision_) {
    message_ = "the segments were edited during the run: Regenerate draws them";
  } else {
    lineart_editor_.adopt(std::move(scene.segmentation), std::move(scene.object_id));
    lineart_made_with_ = scene.settings;
    lineart_backbones_ = std::move(scene.backbones);
  }
  lineart_overlay_key_ = ~0ull;
}

void Session::request_lineart(bool automatic_segments) {
  if (!scene_.has_model()) {
    message_ = "regenerate needs the model (the folder's report names none that is still there)";
    return;
  }
  const LineartSettings settings = lineart_settings_;
  std::optional<SegmentsFile> segments;
  std::string note;
  if (!automatic_segments && lineart_editor_.ready()) {
    // The edited partition goes through segments.json's own reader, as `relievo lineart --segments`.
    if (same_canvas(settings, lineart_made_with_))
      segments = parse_segments(lineart_editor_.segments_json(), "the edited segments");
    else
      note = " (the canvas changed: automatic segments)";
  }
  worker_.request(
      [model = scene_.model, settings, segments, canvas_color = scene_.canvas_color](JobProgress& progress) {
        Scene scene;
        scene.canvas_color = canvas_color;  // the painting's, which adopting the scene keeps
        scene.lineart = regenerate_lineart(model, settings, segments, progress);
        return scene;
      });
  lineart_requested_revision_ = lineart_editor_.revision();
  since_request_ = Stopwatch();
  regenerate_failed_ = false;
  message_ = "regenerating the line art" + note + "...";
}

void Session::lineart_mouse(const FrameInput& in, const Pane& pane) {
  if (!lineart_editor_.ready() || !lineart_renderer_.ready()) return;
  const glm::vec2 size(pane.size);
  const CanvasFit fit = fit_canvas(lineart_renderer_.canvas(), pane.aspect());
  const glm::vec2 p =
      fit.canvas_point(pane_local(in.cursor, pane.origin, pane.size, window_.framebuffer_size().y), size);
  if (in.left_pressed)
    lineart_editor_.press(p, in.shift, in.control);
  else if (in.left)
    lineart_editor_.move(p);
  if (in.left_released) {
    lineart_editor_.release(p, 3.0f * fit.canvas_per_pixel(size));  // a click may wobble 3 pixels
    message_ = lineart_editor_.message();
  }
}

void Session::run_mouse_script() {
  if (!available(ViewMode::lineart))
    throw InputError(options_.input.string(), "has nothing to show in lineart mode" +
                                                  (message_.empty() ? std::string() : " (" + message_ + ")"));
  const Pane pane = panes().front();
  for (const MouseGesture& gesture : options_.mouse) {
    FrameInput in;
    in.shift = gesture.shift;
    in.control = gesture.control;
    in.left = in.left_pressed = true;
    for (size_t i = 0; i < gesture.points.size(); ++i) {
      in.cursor = gesture.points[i];
      lineart_mouse(in, pane);
      in.left_pressed = false;
    }
    in.left = false;
    in.left_released = true;
    lineart_mouse(in, pane);
  }
  if (lineart_editor_.edited() && scene_.has_model()) {
    request_lineart(false);
    wait_for_worker();
  }
}

void Session::save_segments(const std::filesystem::path& path) {
  if (!lineart_editor_.ready())
    throw InputError(options_.input.string(), "has no line art whose segments could be saved");
  write_json(path, lineart_editor_.segments_json());  // a temporary file renamed into place
  message_ = "saved " + path.string();
}

void Session::save_segments_from_panel() {
  try {
    save_segments(state_.segments_path);
  } catch (const std::exception& e) {
    message_ = std::string("saving the segments failed: ") + e.what();
  }
}

void Session::undo_segment_edit() {
  message_ = lineart_editor_.undo() ? lineart_editor_.message() : "nothing to undo";
}

void Session::update_lineart_overlay(const Pane& pane) {
  if (!lineart_editor_.ready() || !lineart_renderer_.ready()) return;
  const CanvasFit fit = fit_canvas(lineart_renderer_.canvas(), pane.aspect());
  const float marker = 7.0f * fit.canvas_per_pixel(glm::vec2(pane.size));  // markers 7 window pixels across
  const uint64_t key = lineart_editor_.revision() * 0x9e3779b97f4a7c15ull ^
                       uint64_t(lineart_editor_.stroke().size()) << 32 ^ std::bit_cast<uint32_t>(marker);
  if (key == lineart_overlay_key_) return;
  lineart_renderer_.set_overlay(
      lineart_overlay(lineart_editor_.segmentation(), lineart_backbones_, lineart_editor_.stroke(), marker));
  lineart_overlay_key_ = key;
}

std::string Session::default_segments_path() const {
  if (!lineart_folder_.empty()) return (lineart_folder_ / "segments.json").string();
  if (!scene_.model_path.empty())
    return (scene_.model_path.parent_path() / (scene_.model_path.stem().string() + "_segments.json"))
        .string();
  return "segments.json";
}

}  // namespace relievo::view
