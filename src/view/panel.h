// The parameter panel (Dear ImGui): mode and layout, the live view parameters (outline, shading, light,
// material, relief-mapping steps, brush) and, through draw_pipeline_controls, every pipeline parameter
// (in line-art mode draw_lineart_controls and the segment editing), with Regenerate and its progress bar.
// Draws into the current Gui frame; changes ViewState directly.
#pragma once

#include <cstddef>
#include <string>

#include "view/lineart_scene.h"
#include "view/view_state.h"

namespace relievo {
struct GenerateParams;
}

namespace relievo::view {

/// What the panel shows but does not change.
struct PanelInfo {
  double frame_ms = 0.0;  ///< median of recent frames
  std::string renderer;   ///< GL_RENDERER / GL_VERSION
  bool has_model = false, has_relief = false, has_meshes = false, has_strokes = false, has_lineart = false;
  bool has_lic = false;          ///< the line art has its LIC image
  size_t lineart_regions = 0;    ///< regions being edited
  bool segments_edited = false;  ///< the segments changed since the drawing was made
  size_t model_triangles = 0;
  size_t smoothed_positions = 0;  ///< split-normal positions the hull smooths
  size_t stroke_meshes = 0, mesh_triangles = 0, strokes = 0;
  bool regenerating = false;
  float progress = 0.0f;  ///< of the running regenerate, [0, 1]
  std::string stage;      ///< its current stage
  std::string message;    ///< last result or error, one line
};

/// What the user asked for this frame.
struct PanelActions {
  bool regenerate = false;
  bool save = false;
  bool reset_camera = false;
  bool material_changed = false;    ///< state.material_style changed: reload the preset
  bool automatic_segments = false;  ///< line art: regenerate with the automatic segmentation
  bool undo = false;                ///< line art: undo the last segment edit
  bool save_segments = false;       ///< line art: write segments.json to state.segments_path
};

/// In line-art mode the pipeline section holds the line-art parameters (`lineart`) and the segment
/// editing instead of the painting pipeline's (`pipeline`).
PanelActions draw_panel(ViewState& state, GenerateParams& pipeline, LineartSettings& lineart,
                        const PanelInfo& info);

}  // namespace relievo::view
