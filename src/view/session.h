// Session: one run of relievo-view — the window, the renderers of the five modes, the scene, the view
// state, the painter, the line-art editor and the regenerate worker — and its frame loop. run_viewer
// (viewer.h) drives it. Internal to the view stage.
#pragma once

#include <filesystem>
#include <glm/glm.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/report.h"
#include "view/frame_times.h"
#include "view/input.h"
#include "view/lineart_editor.h"
#include "view/lineart_renderer.h"
#include "view/lineart_scene.h"
#include "view/model_renderer.h"
#include "view/panel.h"
#include "view/pipeline.h"
#include "view/planar_stroke_renderer.h"
#include "view/regenerate_worker.h"
#include "view/relief_renderer.h"
#include "view/render_target.h"
#include "view/scene.h"
#include "view/stroke_mesh_renderer.h"
#include "view/vertex_painter.h"
#include "view/view_options.h"
#include "view/view_state.h"
#include "view/window.h"

namespace relievo::view {

class Gui;

/// Timings of the latest regenerate, from the request to the first frame showing its result.
struct RegenerateTiming {
  double pipeline_ms = 0.0;     ///< the job on the worker
  double upload_ms = 0.0;       ///< swapping the scene in and uploading it
  double first_frame_ms = 0.0;  ///< request → first finished frame with the result
};

class Session {
 public:
  /// Opens the window and uploads the scene. @throws GlError, InputError.
  Session(const ViewOptions& options, Scene scene);
  ~Session();

  /// The interactive loop, until the window closes.
  void run_interactive();
  /// Renders options.frame_count() frames, then writes the screenshot and the frame-time JSON.
  void run_automated();

 private:
  /// A part of the window showing one mode; origin bottom-left (GL), pixels.
  struct Pane {
    glm::ivec2 origin{0};
    glm::ivec2 size{1};
    ViewMode mode = ViewMode::model;
    float aspect() const { return float(size.x) / float(std::max(size.y, 1)); }
  };

  bool available(ViewMode mode) const;
  std::vector<Pane> panes() const;
  std::optional<Pane> pane_under(glm::vec2 cursor) const;
  OrbitCamera& camera_for(ViewMode mode);
  void reset_cameras();
  void adopt(Scene scene);
  void apply_material(Style style);

  void frame(bool show_gui);
  void handle_input(const FrameInput& in);
  void handle_key(int key);
  void paint(const FrameInput& in, const Pane& pane);
  void paint_from_options();
  void follow_light(glm::vec2 cursor);
  void update_model_light();
  void request_regenerate();
  void poll_worker();
  // Line art (session_lineart.cpp).
  void adopt_lineart(LineartScene scene);
  void request_lineart(bool automatic_segments);
  void lineart_mouse(const FrameInput& in, const Pane& pane);
  void run_mouse_script();
  void save_segments(const std::filesystem::path& path);
  void save_segments_from_panel();
  void undo_segment_edit();
  void update_lineart_overlay(const Pane& pane);
  std::string default_segments_path() const;
  void wait_for_worker();
  void save_model();
  void draw_scene();
  PanelInfo panel_info() const;
  void write_outputs() const;

  ViewOptions options_;
  Window window_;
  std::unique_ptr<Input> input_;  ///< null when headless
  std::unique_ptr<Gui> gui_;      ///< null when headless
  std::filesystem::path shader_directory_;
  ModelRenderer model_renderer_;
  ReliefRenderer relief_renderer_;
  StrokeMeshRenderer mesh_renderer_;
  PlanarStrokeRenderer stroke_renderer_;
  LineartRenderer lineart_renderer_;
  RenderTarget target_;

  Scene scene_;
  ViewState state_;
  GenerateParams pipeline_;
  OrbitCamera model_camera_, relief_camera_, mesh_camera_;
  glm::ivec2 camera_size_{0};  ///< the window size the cameras were framed for
  VertexPainter painter_;
  glm::vec2 last_dab_{-1e9f};
  bool painted_since_regenerate_ = false;

  LineartEditor lineart_editor_;
  LineartSettings lineart_settings_;   ///< the panel's, for the next run
  LineartSettings lineart_made_with_;  ///< what made the segmentation being edited
  std::vector<std::vector<glm::vec2>> lineart_backbones_;
  std::filesystem::path lineart_folder_;     ///< the lineart folder opened, if any
  uint64_t lineart_requested_revision_ = 0;  ///< the editor's revision when the last run was asked for
  uint64_t lineart_overlay_key_ = ~0ull;     ///< what the uploaded overlay shows (see update_lineart_overlay)

  RegenerateWorker worker_;
  Stopwatch since_request_;
  bool awaiting_first_frame_ = false;
  bool regenerate_failed_ = false;  ///< the last run failed: no automatic retry
  RegenerateTiming regenerate_timing_;
  std::vector<RegenerateTiming> warm_regenerates_;  ///< --regenerate N
  FrameTimes times_;
  std::string message_;
  bool capture_window_ = false;  ///< read the window back this frame (--window-screenshot)
  Image<Rgb8> window_capture_;
};

}  // namespace relievo::view
