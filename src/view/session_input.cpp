// Session: input (keys, mouse, light, painting) and the regenerate round trip.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <chrono>
#include <exception>
#include <thread>

#include "core/error.h"
#include "mesh/save.h"
#include "view/gui.h"
#include "view/session.h"

namespace relievo::view {

void Session::handle_key(int key) {
  switch (key) {
    case GLFW_KEY_1:
      state_.mode = ViewMode::model;
      state_.side_by_side = false;
      break;
    case GLFW_KEY_2:
      state_.mode = ViewMode::relief;
      state_.side_by_side = false;
      break;
    case GLFW_KEY_3:
      state_.mode = ViewMode::mesh;
      state_.side_by_side = false;
      break;
    case GLFW_KEY_4:
      state_.mode = ViewMode::strokes;
      state_.side_by_side = false;
      break;
    case GLFW_KEY_5:
      state_.mode = ViewMode::lineart;
      state_.side_by_side = false;
      break;
    case GLFW_KEY_I:
      state_.show_lic = !state_.show_lic;
      break;
    case GLFW_KEY_B:
      state_.show_segments = !state_.show_segments;
      break;
    case GLFW_KEY_U:
      undo_segment_edit();
      break;
    case GLFW_KEY_W:
      save_segments_from_panel();
      break;
    case GLFW_KEY_S:
      state_.side_by_side = !state_.side_by_side;
      camera_size_ = glm::ivec2(0);
      break;
    case GLFW_KEY_TAB:
      state_.show_panel = !state_.show_panel;
      break;
    case GLFW_KEY_R:
      request_regenerate();
      break;
    case GLFW_KEY_P:
      state_.painting = !state_.painting;
      break;
    case GLFW_KEY_L:
      state_.light_follows_mouse = !state_.light_follows_mouse;
      if (state_.light_follows_mouse) state_.model_light_follows = true;
      break;
    case GLFW_KEY_C:
      reset_cameras();
      break;
    case GLFW_KEY_ESCAPE:
      window_.request_close();
      break;
    default:
      break;
  }
}

void Session::handle_input(const FrameInput& in) {
  const bool gui_keys = state_.show_panel && gui_ && gui_->wants_keyboard();
  const bool gui_mouse = state_.show_panel && gui_ && gui_->wants_mouse();
  if (!gui_keys)
    for (const int key : in.keys) handle_key(key);
  if (gui_mouse) return;
  const std::optional<Pane> pane = pane_under(in.cursor);
  if (!pane) return;
  if (pane->mode == ViewMode::lineart) {
    lineart_mouse(in, *pane);
    return;
  }
  if (state_.light_follows_mouse && !in.left && !in.right) follow_light(in.cursor);  // not while dragging
  const bool painting = state_.painting && pane->mode == ViewMode::model && scene_.has_model();
  if (painting && (in.left || in.left_released)) {
    paint(in, *pane);
  } else if ((in.left || in.right) && pane->mode != ViewMode::strokes) {
    camera_for(pane->mode).orbit(in.drag, float(pane->size.y));
  }
  if (in.scroll != 0.0f && pane->mode != ViewMode::strokes) camera_for(pane->mode).zoom(in.scroll);
}

void Session::follow_light(glm::vec2 cursor) {
  const std::optional<Pane> pane = pane_under(cursor);
  if (!pane) return;
  const float height = float(window_.framebuffer_size().y);
  // The cursor relative to the pane, origin top-left.
  const glm::vec2 local(cursor.x - float(pane->origin.x),
                        cursor.y - (height - float(pane->origin.y + pane->size.y)));
  const glm::vec2 size(pane->size);
  glm::vec2 point;
  if (pane->mode == ViewMode::relief)
    point = point_on_canvas(relief_camera_, local, size);
  else if (pane->mode == ViewMode::mesh)
    point = point_on_canvas(mesh_camera_, local, size);
  else
    point =
        point_on_canvas(relief_camera(scene_.extent(), pane->aspect(), relief_renderer_.top()), local, size);
  state_.relief.light = glm::vec3(point, state_.relief.light.z);  // the height stays the panel's
}

void Session::paint(const FrameInput& in, const Pane& pane) {
  if (in.left_released) {
    last_dab_ = glm::vec2(-1e9f);
    if (painted_since_regenerate_ && available(ViewMode::relief)) request_regenerate();
    return;
  }
  if (!in.left_pressed && glm::length(in.cursor - last_dab_) < 2.0f) return;
  last_dab_ = in.cursor;
  const float height = float(window_.framebuffer_size().y);
  const glm::vec2 local(in.cursor.x - float(pane.origin.x),
                        in.cursor.y - (height - float(pane.origin.y + pane.size.y)));
  BrushSettings brush = state_.brush;
  if (in.shift) brush.mode = BrushMode::erase;
  if (in.control) brush.mode = BrushMode::smooth;
  if (painter_.dab(&scene_.model, model_camera_.ray(local, glm::vec2(pane.size)), brush)) {
    model_renderer_.update_colors(scene_.model);
    painted_since_regenerate_ = true;
  }
}

void Session::paint_from_options() {
  if (!scene_.has_model()) throw InputError(options_.input.string(), "has no model to paint");
  const Pane pane = panes().front();
  if (pane.mode != ViewMode::model) throw UsageError("--paint needs --mode model or --side-by-side");
  if (window_.framebuffer_size() != camera_size_) reset_cameras();
  const BrushSettings brush =
      options_.brush.empty() ? state_.brush : parse_brush(options_.brush, state_.brush);
  for (const glm::vec2 pixel : options_.paint) {
    const glm::vec2 local(pixel.x - float(pane.origin.x), pixel.y);
    painter_.dab(&scene_.model, model_camera_.ray(local, glm::vec2(pane.size)), brush);
  }
  model_renderer_.update_colors(scene_.model);
}

void Session::request_regenerate() {
  if (state_.mode == ViewMode::lineart && !state_.side_by_side) {
    request_lineart(false);
    return;
  }
  if (!scene_.has_model()) {
    message_ = "regenerate needs a model";
    return;
  }
  GenerateParams settings = pipeline_;
  settings.outline = state_.model.look;
  worker_.request([model = scene_.model, settings](JobProgress& progress) {
    return regenerate(model, settings, progress);
  });
  since_request_ = Stopwatch();
  regenerate_failed_ = false;
  painted_since_regenerate_ = false;
  message_ = "regenerating...";
}

void Session::poll_worker() {
  RegenerateResult result;
  if (!worker_.take_result(&result)) return;
  if (!result.succeeded) {
    message_ = "regenerate failed: " + result.error;
    regenerate_failed_ = true;  // no automatic retry until asked again
    return;
  }
  const Stopwatch upload;
  result.scene.model = Mesh();  // the model may have been painted meanwhile: keep the live one
  adopt(std::move(result.scene));
  regenerate_timing_.pipeline_ms = result.ms;
  regenerate_timing_.upload_ms = upload.elapsed_ms();
  awaiting_first_frame_ = true;
  message_ = "regenerated in " + std::to_string(int(result.ms + 0.5)) + " ms";
}

void Session::wait_for_worker() {
  while (worker_.busy()) {
    window_.poll_events();
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  poll_worker();
}

void Session::save_model() {
  if (!scene_.has_model()) return;
  try {
    save_mesh(state_.save_path, scene_.model);
    message_ = "saved " + state_.save_path;
  } catch (const std::exception& e) {
    message_ = std::string("save failed: ") + e.what();
  }
}

}  // namespace relievo::view
