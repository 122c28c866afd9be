#include "view/session.h"

#include <algorithm>
#include <nlohmann/json.hpp>

#include "compose/srgb.h"
#include "core/error.h"
#include "core/png.h"
#include "mesh/save.h"
#include "render/material.h"
#include "render/preview.h"
#include "view/gui.h"
#include "view/shader_source.h"

namespace relievo::view {

namespace {

WindowSettings window_settings(const ViewOptions& options) {
  WindowSettings settings;
  settings.width = options.size.x;
  settings.height = options.size.y;
  settings.visible = !options.automated();
  settings.vsync = !options.automated();
  settings.headless = options.headless;
  settings.title = "relievo-view — " + options.input.filename().string();
  return settings;
}

void clear_pane(glm::ivec2 origin, glm::ivec2 size, glm::vec3 linear) {
  const glm::vec3 c = srgb_encode(linear);
  glViewport(origin.x, origin.y, size.x, size.y);
  glEnable(GL_SCISSOR_TEST);
  glScissor(origin.x, origin.y, size.x, size.y);
  glClearColor(c.r, c.g, c.b, 1.0f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
}

}  // namespace

Session::Session(const ViewOptions& options, Scene scene)
    : options_(options),
      window_(window_settings(options)),
      input_(window_.headless() ? nullptr : std::make_unique<Input>(window_.handle())),
      gui_(window_.headless() ? nullptr : std::make_unique<Gui>(window_.handle())),
      shader_directory_(shader_directory()),
      model_renderer_(shader_directory_),
      relief_renderer_(shader_directory_),
      mesh_renderer_(shader_directory_),
      stroke_renderer_(shader_directory_),
      lineart_renderer_(shader_directory_) {
  // Settings first: the generate run's parameters (or the style's interactive preset), options override.
  const Style style = scene.style.empty() ? Style::oil : parse_style(scene.style);
  pipeline_ = scene.has_parameters ? scene.parameters : interactive_settings(style);
  if (options.yaw) pipeline_.canvas.framing.yaw_degrees = *options.yaw;
  if (options.pitch) pipeline_.canvas.framing.pitch_degrees = *options.pitch;
  state_.model.look = pipeline_.outline;
  state_.material_style = pipeline_.style;
  state_.relief.material = pipeline_.material.shading;  // exactly the preview's, custom values included
  if (options.material) apply_material(*options.material);
  if (options.shading) state_.model.shading = *options.shading;
  state_.relief.self_shadowing = !options.no_shadows;
  state_.relief.light_size = pipeline_.preview.light_size;  // the preview's soft light
  relief_renderer_.set_timing(options.automated());
  state_.model.look.silhouette_only = options.silhouette_only;
  state_.model.look.hull.constant_width = options.constant_width;
  state_.side_by_side = options.side_by_side;
  state_.show_panel = !options.automated() || options.panel;
  state_.show_lic = options.lic;
  state_.show_segments = !options.no_segments;
  // A lineart folder's canvas is the model view's too (a generate folder's parameters have their own).
  lineart_settings_ = scene.lineart ? scene.lineart->settings : interactive_lineart_settings();
  if (options.yaw) lineart_settings_.pipeline.canvas.framing.yaw_degrees = *options.yaw;
  if (options.pitch) lineart_settings_.pipeline.canvas.framing.pitch_degrees = *options.pitch;
  if (scene.lineart && !scene.has_parameters)
    pipeline_.canvas.framing = lineart_settings_.pipeline.canvas.framing;
  if (scene.lineart) lineart_folder_ = scene.lineart->folder;
  adopt(std::move(scene));
  if (!scene_.model_path.empty())
    state_.save_path =
        (scene_.model_path.parent_path() / (scene_.model_path.stem().string() + "_painted.ply")).string();
  state_.segments_path = default_segments_path();
  state_.mode = options.mode.value_or(available(ViewMode::relief)    ? ViewMode::relief
                                      : available(ViewMode::lineart) ? ViewMode::lineart
                                                                     : ViewMode::model);

  const glm::vec2 extent = scene_.extent();
  if (!options.light.empty()) {
    // z defaults to generate's preview light height.
    const std::vector<float>& l = options.light;
    const glm::vec3 offset(l[0], l[1], l.size() == 3 ? l[2] : pipeline_.light_offset.z);
    state_.relief.light = light_from_offset(offset, extent.y);
    state_.light_follows_mouse = false;
  } else {
    state_.relief.light = scene_.light.value_or(light_from_offset(pipeline_.light_offset, extent.y));
  }
  if (options.automated()) state_.light_follows_mouse = false;
  // The model keeps outline.png's light unless the light is placed (by the mouse or --light).
  state_.model_light_follows = state_.light_follows_mouse || !options.light.empty();
  update_model_light();
}

Session::~Session() = default;

bool Session::available(ViewMode mode) const {
  switch (mode) {
    case ViewMode::model:
      return model_renderer_.ready();
    case ViewMode::relief:
      return relief_renderer_.ready();
    case ViewMode::mesh:
      return mesh_renderer_.ready();
    case ViewMode::strokes:
      return stroke_renderer_.ready();
    case ViewMode::lineart:
      return lineart_renderer_.ready();
  }
  return false;
}

void Session::apply_material(Style style) {
  state_.material_style = style;
  pipeline_.style = style;
  pipeline_.material = material_preset(style);
  state_.relief.material = pipeline_.material.shading;
}

void Session::adopt(Scene scene) {
  const bool had[4] = {available(ViewMode::model), available(ViewMode::relief), available(ViewMode::mesh),
                       available(ViewMode::strokes)};
  if (scene.lineart) adopt_lineart(std::move(*scene.lineart));
  const glm::vec2 extent = scene_.extent();
  if (scene.has_model()) {
    model_renderer_.set_mesh(scene.model);
    painter_.set_mesh(scene.model);
    scene_.model = std::move(scene.model);
    scene_.model_path = scene.model_path;
  }
  if (scene.has_relief()) {
    relief_renderer_.upload(scene.relief);
    scene_.relief = std::move(scene.relief);
  }
  scene_.canvas_color = scene.canvas_color;
  if (scene.canvas_size.x > 0) scene_.canvas_size = scene.canvas_size;
  if (!scene.stroke_meshes.empty()) {
    mesh_renderer_.set_meshes(scene.stroke_meshes, scene_.extent(), scene_.canvas_color);
    scene_.stroke_meshes = std::move(scene.stroke_meshes);
  }
  if (!scene.strokes.empty()) {
    stroke_renderer_.set_strokes(scene.strokes, scene_.canvas_size);
    scene_.strokes = std::move(scene.strokes);
  }
  if (scene.light) {
    scene_.light = scene.light;
    if (options_.light.empty()) state_.relief.light = *scene.light;  // the preview's light until placed
  }
  if (!scene.style.empty()) scene_.style = scene.style;
  // Reframe only when something new appears, so a regenerate keeps the user's view.
  const bool now[4] = {available(ViewMode::model), available(ViewMode::relief), available(ViewMode::mesh),
                       available(ViewMode::strokes)};
  if (!std::equal(had, had + 4, now) || extent != scene_.extent()) camera_size_ = glm::ivec2(0);
}

std::vector<Session::Pane> Session::panes() const {
  const glm::ivec2 size = glm::max(window_.framebuffer_size(), glm::ivec2(1));
  if (!state_.side_by_side) return {Pane{glm::ivec2(0), size, state_.mode}};
  const int half = size.x / 2;
  return {Pane{glm::ivec2(0), {half, size.y}, ViewMode::model},
          Pane{glm::ivec2(half, 0), {size.x - half, size.y}, ViewMode::relief}};
}

std::optional<Session::Pane> Session::pane_under(glm::vec2 cursor) const {
  const float height = float(window_.framebuffer_size().y);
  for (const Pane& p : panes()) {
    const glm::vec2 gl(cursor.x, height - cursor.y);
    if (gl.x >= float(p.origin.x) && gl.x < float(p.origin.x + p.size.x) && gl.y >= float(p.origin.y) &&
        gl.y < float(p.origin.y + p.size.y))
      return p;
  }
  return std::nullopt;
}

OrbitCamera& Session::camera_for(ViewMode mode) {
  switch (mode) {
    case ViewMode::relief:
      return relief_camera_;
    case ViewMode::mesh:
      return mesh_camera_;
    default:
      return model_camera_;
  }
}

void Session::reset_cameras() {
  const std::vector<Pane> list = panes();
  const float aspect = list.front().aspect();
  // The model as the canvas camera sees it, so it sits beside its relief.
  const FramingParams& framing = pipeline_.canvas.framing;
  if (model_renderer_.ready())
    model_camera_ = model_renderer_.default_camera(aspect, framing.yaw_degrees, framing.pitch_degrees);
  relief_camera_ = relief_camera(scene_.extent(), list.back().aspect(), relief_renderer_.top());
  if (mesh_renderer_.ready()) mesh_camera_ = mesh_renderer_.default_camera(aspect);
  // --tilt turns the relief and mesh views (the relief's default is the straight top view).
  if (options_.tilt)
    for (OrbitCamera* camera : {&relief_camera_, &mesh_camera_}) {
      camera->yaw = glm::radians(options_.tilt->x);
      camera->pitch = glm::radians(options_.tilt->y);
    }
  camera_size_ = window_.framebuffer_size();
}

void Session::update_model_light() {
  if (!state_.model_light_follows) return;
  // The viewport stands for the canvas: the light shines from its relief-space point toward the centre.
  const glm::vec2 centre = 0.5f * scene_.extent();
  const glm::vec3 light = state_.relief.light;
  state_.model.look.light_direction =
      glm::normalize(glm::vec3(light.x - centre.x, light.y - centre.y, std::max(light.z, 1e-3f)));
}

void Session::draw_scene() {
  const glm::ivec2 size = window_.framebuffer_size();
  if (size != camera_size_) reset_cameras();
  target_.resize(size);
  target_.bind();
  for (const Pane& pane : panes()) {
    const float aspect = pane.aspect();
    switch (pane.mode) {
      case ViewMode::model:
        clear_pane(pane.origin, pane.size, state_.model.look.background);
        model_renderer_.draw(model_camera_, aspect, state_.model);
        break;
      case ViewMode::relief:
        clear_pane(pane.origin, pane.size, state_.relief.background);
        relief_renderer_.draw(relief_camera_, aspect, state_.relief);
        break;
      case ViewMode::mesh:
        clear_pane(pane.origin, pane.size, state_.relief.background);
        mesh_renderer_.draw(mesh_camera_, aspect, state_.relief.light, state_.relief.material);
        break;
      case ViewMode::strokes:
        clear_pane(pane.origin, pane.size, state_.relief.background);
        stroke_renderer_.draw(aspect, scene_.canvas_color);
        break;
      case ViewMode::lineart:
        clear_pane(pane.origin, pane.size, state_.relief.background);
        update_lineart_overlay(pane);
        lineart_renderer_.draw(aspect, state_.show_lic, state_.show_segments);
        break;
    }
  }
  check_gl("drawing the scene");
}

void Session::frame(bool show_gui) {
  show_gui = show_gui && gui_ != nullptr;
  window_.poll_events();
  poll_worker();
  if (show_gui) gui_->begin_frame();
  if (input_) handle_input(input_->next(window_.cursor()));
  if (show_gui) {
    const PanelActions actions = draw_panel(state_, pipeline_, lineart_settings_, panel_info());
    if (actions.material_changed) apply_material(state_.material_style);
    if (actions.reset_camera) reset_cameras();
    if (actions.regenerate) request_regenerate();
    if (actions.automatic_segments) request_lineart(true);
    if (actions.undo) undo_segment_edit();
    if (actions.save) save_model();
    if (actions.save_segments) save_segments_from_panel();
  }
  update_model_light();
  draw_scene();
  if (window_.headless()) return;  // no window: the render target is the picture
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, window_.framebuffer_size().x, window_.framebuffer_size().y);
  target_.blit_to_window(glm::ivec2(0));
  if (show_gui) gui_->end_frame();
  if (capture_window_) window_capture_ = RenderTarget::read_window(window_.framebuffer_size());
  window_.swap_buffers();
}

void Session::run_interactive() {
  Stopwatch clock;
  while (!window_.should_close()) {
    // A pane whose mode has no data yet (mesh, strokes, relief from a model) starts a regenerate.
    bool missing = false;
    for (const Pane& pane : panes()) missing |= !available(pane.mode);
    if (missing && scene_.has_model() && !worker_.busy() && !regenerate_failed_) request_regenerate();
    frame(state_.show_panel);
    times_.add(clock.lap_ms());
    if (times_.ms.size() > 120) times_.ms.erase(times_.ms.begin());
    if (awaiting_first_frame_) {
      regenerate_timing_.first_frame_ms = since_request_.elapsed_ms();
      awaiting_first_frame_ = false;
    }
  }
}

void Session::run_automated() {
  // Paint first (--paint), so that the modes made from the model show the paint.
  const bool painted = !options_.paint.empty();
  if (painted) paint_from_options();
  // A mode the input cannot show directly (mesh or strokes from a model), or any mode made from a model
  // that was just painted, is regenerated first.
  bool regenerate = false;
  for (const Pane& pane : panes())
    regenerate |= pane.mode != ViewMode::model && (!available(pane.mode) || painted);
  if (regenerate && scene_.has_model()) {
    request_regenerate();
    wait_for_worker();
  }
  if (!options_.mouse.empty()) run_mouse_script();
  for (const Pane& pane : panes())
    if (!available(pane.mode))
      throw InputError(options_.input.string(), std::string("has nothing to show in ") +
                                                    mode_name(pane.mode) + " mode" +
                                                    (message_.empty() ? "" : " (" + message_ + ")"));
  const int frames = options_.frame_count();
  // --moving-light: the light circles the canvas as the cursor would move it (a shadow pass per frame).
  const std::vector<glm::vec3> lights = options_.moving_light
                                            ? turntable_lights(state_.relief.light, scene_.extent().y, frames)
                                            : std::vector<glm::vec3>();
  for (int i = 0; i < frames; ++i) {
    if (!lights.empty()) state_.relief.light = lights[size_t(i)];
    capture_window_ = i + 1 == frames && !options_.window_screenshot.empty();
    Stopwatch clock;
    const double cpu_start = process_cpu_ms();
    frame(state_.show_panel);
    glFinish();  // count the whole frame, not just its submission
    times_.add(clock.elapsed_ms(), process_cpu_ms() - cpu_start);
    if (awaiting_first_frame_) {
      regenerate_timing_.first_frame_ms = since_request_.elapsed_ms();
      awaiting_first_frame_ = false;
    }
  }
  // --regenerate N: the warm round trip painting and sliders go through (pipeline, upload, first frame).
  for (int k = 0; k < options_.regenerate_runs && scene_.has_model(); ++k) {
    request_regenerate();
    wait_for_worker();
    frame(state_.show_panel);
    glFinish();
    regenerate_timing_.first_frame_ms = since_request_.elapsed_ms();
    awaiting_first_frame_ = false;
    warm_regenerates_.push_back(regenerate_timing_);
  }
  write_outputs();
  if (!options_.save_segments.empty()) save_segments(options_.save_segments);
  if (!options_.save.empty()) {
    if (!scene_.has_model()) throw InputError(options_.input.string(), "has no model to save");
    save_mesh(options_.save, scene_.model);
  }
}

}  // namespace relievo::view
