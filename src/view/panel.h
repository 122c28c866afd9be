// The parameter panel (Dear ImGui): mode and layout, the live view parameters (outline, shading, light,
// material, relief-mapping steps, brush) and, through draw_pipeline_controls, every pipeline parameter,
// with Regenerate and its progress bar. Draws into the current Gui frame; changes ViewState directly.
#pragma once

#include <cstddef>
#include <string>

#include "view/view_state.h"

namespace relievo {
struct GenerateParams;
}

namespace relievo::view {

/// What the panel shows but does not change.
struct PanelInfo {
  double frame_ms = 0.0;  ///< median of recent frames
  std::string renderer;   ///< GL_RENDERER / GL_VERSION
  bool has_model = false, has_relief = false, has_meshes = false, has_strokes = false;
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
  bool material_changed = false;  ///< state.material_style changed: reload the preset
};

PanelActions draw_panel(ViewState& state, GenerateParams& pipeline, const PanelInfo& info);

}  // namespace relievo::view
