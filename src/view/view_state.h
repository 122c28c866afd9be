// ViewState: every setting the user changes while viewing (keys, mouse, the panel). Plain data: the
// panel edits it, the viewer reads it each frame.
#pragma once

#include <glm/glm.hpp>
#include <string>

#include "relief/style.h"
#include "view/model_renderer.h"
#include "view/relief_renderer.h"
#include "view/vertex_brush.h"
#include "view/view_options.h"

namespace relievo::view {

struct ViewState {
  ViewMode mode = ViewMode::model;
  bool side_by_side = false;  ///< model (left) beside relief (right)
  bool show_panel = true;

  ModelSettings model;                ///< mode 1
  ReliefSettings relief;              ///< mode 2 (its light and material serve mode 3 too)
  Style material_style = Style::oil;  ///< the material preset in relief.material

  // The light: a relief-space point (canvas width = 1). It follows the cursor over the relief / meshes;
  // model mode turns it into a view-space direction from the canvas centre.
  bool light_follows_mouse = true;
  bool model_light_follows = true;  ///< model mode lit from the light point (else outline.png's light)

  // Vertex painting (model mode).
  bool painting = false;
  BrushSettings brush;
  std::string save_path;  ///< where "Save" writes the painted model (.ply or .glb)

  // Line art (mode 5).
  bool show_lic = false;      ///< the LIC image under the drawing
  bool show_segments = true;  ///< region boundaries, backbones and seeds over it
  std::string segments_path;  ///< where "Save segments" writes segments.json
};

}  // namespace relievo::view
