// ViewOptions: what relievo-view was asked to do, and the parsers of its option values that CLI11 calls
// (src/app/view_main.cpp declares the options; every value is checked there before a window opens).
//   relievo-view INPUT [--mode model|relief|mesh|strokes|lineart] [--light x,y[,z]] [--size WxH]
//                [--frames N] [--screenshot FILE] ...
// INPUT is a model file (OBJ, PLY, OFF, STL, glTF/GLB), a `relievo generate` or a `relievo lineart` output
// folder.
#pragma once

#include <filesystem>
#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "relief/style.h"
#include "view/model_renderer.h"
#include "view/vertex_brush.h"

namespace relievo::view {

/// The five modes, numbered as their keys 1–5.
enum class ViewMode { model = 1, relief = 2, mesh = 3, strokes = 4, lineart = 5 };

const char* mode_name(ViewMode mode);
/// "model", "relief", "mesh", "strokes" or "lineart". @throws UsageError otherwise.
ViewMode parse_mode(const std::string& text);
/// The names of --mode, in key order.
std::vector<std::string> mode_names();
/// The model shadings by their --shading names: toon, lambert, colors.
std::vector<std::pair<std::string, ModelShading>> shading_choices();
/// The brush of --paint over `defaults`: "MODE[,RADIUS[,STRENGTH]]". @throws UsageError when malformed.
BrushSettings parse_brush(const std::string& text, BrushSettings defaults);
/// "x,y" (finite numbers) of option `option`. @throws UsageError otherwise.
glm::vec2 parse_point(const std::string& text, const std::string& option = "--paint");
/// "WxH" with 16 <= W, H <= 8192. @throws UsageError otherwise.
glm::ivec2 parse_size(const std::string& text);

/// A scripted mouse gesture of --mouse, in window pixels (origin top-left).
struct MouseGesture {
  bool drag = false;  ///< a drag through `points`, else a click at points[0]
  bool shift = false, control = false;
  std::vector<glm::vec2> points;  ///< one for a click, at least two for a drag
};
/// "click:X,Y", "shift-click:X,Y", "ctrl-click:X,Y" or "drag:X,Y;X,Y[;X,Y...]".
/// @throws UsageError otherwise.
MouseGesture parse_mouse(const std::string& text);

struct ViewOptions {
  std::filesystem::path input;
  std::optional<ViewMode> mode;      ///< default: relief for a generate folder, model for a model file
  std::vector<float> light;          ///< --light x,y[,z] (2 or 3 values), empty = default / from report.json
  glm::ivec2 size{1280, 800};        ///< framebuffer size, pixels
  int frames = 0;                    ///< > 0: render this many frames then exit (automation)
  std::filesystem::path screenshot;  ///< PNG written after the last frame (automation; 1 frame by default)
  std::filesystem::path stats;       ///< frame-time JSON; default: the screenshot's path with .json
  std::filesystem::path window_screenshot;  ///< PNG of the whole window, panel included (documentation)
  bool side_by_side = false;                ///< the outlined model beside its relief
  bool headless = false;                    ///< automated runs without X: EGL surfaceless, no window or panel
  bool panel = false;             ///< show the parameter panel in automated runs (always shown otherwise)
  std::optional<Style> material;  ///< relief / mesh material preset; none = the style's
  std::optional<ModelShading> shading;  ///< model shading; none = toon
  bool no_shadows = false;              ///< relief: self-shadowing off
  bool moving_light = false;            ///< automated runs: the light circles the canvas over the frames
  int regenerate_runs = 0;              ///< automated runs: regenerate this many more times after the frames
                                        ///< and record the warm request → first-frame timings
  bool silhouette_only = false;         ///< model: depth test off in the hull pass
  bool constant_width = false;          ///< model: outline width × view distance
  std::optional<float> yaw, pitch;      ///< the canvas camera, degrees, as `relievo generate --yaw/--pitch`:
                                        ///< regenerated reliefs and the model view (default: the parameters')
  std::optional<glm::vec2> tilt;        ///< relief and mesh views turned by (yaw, pitch) degrees
  std::vector<glm::vec2> paint;     ///< automated runs: brush dabs at these pixels (origin top-left) before
                                    ///< the first frame, in model mode (the left pane side by side)
  std::string brush;                ///< --paint brush: "MODE[,RADIUS[,STRENGTH]]", MODE add | erase | smooth,
                                    ///< RADIUS a fraction of the bounding radius; empty = the panel's brush
  std::filesystem::path save;       ///< automated runs: save the (painted) model here after the frames
  bool lic = false;                 ///< line art: the LIC image under the drawing
  bool no_segments = false;         ///< line art: no boundaries, backbones and seeds over it
  std::vector<MouseGesture> mouse;  ///< automated runs: line-art gestures before the first frame
  std::filesystem::path save_segments;  ///< automated runs: write the edited segments.json here

  bool automated() const { return frames > 0 || !screenshot.empty() || !window_screenshot.empty(); }
  int frame_count() const { return frames > 0 ? frames : 1; }
};

}  // namespace relievo::view
