// relievo-view: the interactive relit viewer (src/view). Parses the command line — every value checked by
// CLI11 before a window opens — and maps every failure to a one-line message and the exit codes of
// `relievo`: 0 success, 1 usage error, 2 bad input, 3 any other failure (GL included).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <new>
#include <string>
#include <vector>

#include "app/shared_options.h"
#include "core/error.h"
#include "view/viewer.h"

namespace {

using relievo::finite_range;
using relievo::view::ViewOptions;

// A CLI11 check that runs one of view_options.h's parsers on the value (its UsageError text is the reason).
template <class Parse>
CLI::Validator parsed_by(Parse parse, const std::string& description) {
  return CLI::Validator(
      [parse](std::string& input) -> std::string {
        try {
          parse(input);
        } catch (const relievo::UsageError& e) {
          return e.what();
        }
        return {};
      },
      description);
}

// The option values that need converting after the parse.
struct RawOptions {
  std::string input, mode, size, material, shading;
  std::vector<std::string> paint, mouse;
  std::vector<float> tilt;
  relievo::CameraOptions camera;
};

void add_display_options(CLI::App& app, ViewOptions& options, RawOptions& raw) {
  using namespace relievo::view;
  app.add_option("input", raw.input,
                 "A model file (OBJ, PLY, OFF, STL, glTF/GLB), a `relievo generate` or a `relievo lineart` "
                 "output folder")
      ->required();
  app.add_option("--mode", raw.mode,
                 "model | relief | mesh | strokes | lineart (default: relief for a generate folder, lineart "
                 "for a lineart folder, model for a model)")
      ->check(CLI::IsMember(mode_names()));
  relievo::add_light_option(
      app, "--light", options.light,
      "x,y[,z]: light offset from the canvas centre in canvas widths (x right, y up), z "
      "above the canvas; as `relievo generate --light`",
      -100, 100, 2);
  app.add_option("--size", raw.size, "WxH framebuffer size in pixels, each in [16, 8192] (default 1280x800)")
      ->check(parsed_by(parse_size, "WxH"));
  app.add_flag("--side-by-side", options.side_by_side, "The outlined model beside its relief");
  relievo::add_style_option(app, raw.material, "Relief and mesh material preset", "--material");
  std::vector<std::string> shadings;
  for (const auto& [name, value] : shading_choices()) shadings.push_back(name);
  app.add_option("--shading", raw.shading, "Model shading: toon | lambert | colors")
      ->check(CLI::IsMember(shadings));
  app.add_flag("--no-shadows", options.no_shadows, "Relief: self-shadowing off");
  app.add_flag("--silhouette-only", options.silhouette_only, "Model: outline only on the outer silhouette");
  app.add_flag("--constant-width", options.constant_width, "Model: outline width constant with distance");
  app.add_flag("--lic", options.lic, "Line art: the LIC image of the curvature field under the drawing");
  app.add_flag("--no-segments", options.no_segments,
               "Line art: no region boundaries, backbones and seeds over the drawing");
  // The canvas camera of regenerated reliefs and the model view, as `relievo generate --yaw/--pitch`.
  relievo::add_camera_options(app, raw.camera, false);
  app.add_option("--tilt", raw.tilt,
                 "yaw,pitch degrees: turn the relief and mesh views (default: straight on)")
      ->expected(2)
      ->delimiter(',')
      ->check(finite_range(-3600, 3600));
}

void add_automation_options(CLI::App& app, ViewOptions& options, RawOptions& raw) {
  using namespace relievo::view;
  app.add_option("--frames", options.frames, "Render N frames, write the outputs and exit")
      ->check(finite_range(1, 100000));
  app.add_option("--screenshot", options.screenshot, "Write the last frame as PNG (implies --frames 1)");
  app.add_option("--stats", options.stats, "Frame-time JSON (default: the screenshot path with .json)");
  app.add_option("--window-screenshot", options.window_screenshot,
                 "Write the whole window, panel included, as PNG (with --panel)");
  app.add_flag("--panel", options.panel, "Show the parameter panel in automated runs");
  app.add_flag("--headless", options.headless,
               "Automated runs without an X display: an EGL surfaceless context, no window or panel");
  app.add_flag("--moving-light", options.moving_light,
               "Automated runs: the light circles the canvas over the frames");
  app.add_option("--regenerate", options.regenerate_runs,
                 "Automated runs: regenerate N more times after the frames, timing request → first frame")
      ->check(finite_range(0, 1000));
  app.add_option("--paint", raw.paint, "Automated runs: a brush dab at pixel x,y in model mode (repeatable)")
      ->check(parsed_by([](const std::string& text) { parse_point(text); }, "x,y"));
  app.add_option(
         "--brush", options.brush,
         "Brush of --paint: MODE[,RADIUS[,STRENGTH]], MODE add | erase | smooth, RADIUS a fraction of "
         "the model's radius (default add,0.15,0.5)")
      ->check(parsed_by([](const std::string& text) { parse_brush(text, {}); }, "MODE[,RADIUS[,STRENGTH]]"));
  app.add_option("--save", options.save,
                 "Automated runs: save the painted model (.ply or .glb) after the frames");
  app.add_option("--mouse", raw.mouse,
                 "Automated runs, line art: a gesture at window pixels before the frames (repeatable, in "
                 "order): click:X,Y (backbone seed), shift-click:X,Y (key-rib seed), ctrl-click:X,Y (remove "
                 "a key-rib seed), drag:X,Y;X,Y... (cut a region); the drawing is regenerated after them")
      ->check(parsed_by([](const std::string& text) { parse_mouse(text); }, "GESTURE"));
  app.add_option("--save-segments", options.save_segments,
                 "Automated runs, line art: write the (edited) segments.json here after the frames");
}

// The parsed values in ViewOptions, and the rules between options.
void finish(ViewOptions& options, const RawOptions& raw) {
  using namespace relievo::view;
  options.input = raw.input;
  if (!raw.mode.empty()) options.mode = parse_mode(raw.mode);
  if (!raw.size.empty()) options.size = parse_size(raw.size);
  if (!raw.material.empty()) options.material = relievo::parse_style(raw.material);
  for (const auto& [name, value] : shading_choices())
    if (name == raw.shading) options.shading = value;
  for (const std::string& point : raw.paint) options.paint.push_back(parse_point(point));
  for (const std::string& gesture : raw.mouse) options.mouse.push_back(parse_mouse(gesture));
  if (raw.camera.yaw_option->count()) options.yaw = raw.camera.yaw;
  if (raw.camera.pitch_option->count()) options.pitch = raw.camera.pitch;
  if (!raw.tilt.empty()) options.tilt = glm::vec2(raw.tilt[0], raw.tilt[1]);
  if (options.headless && !options.automated())
    throw relievo::UsageError("--headless needs --frames or --screenshot (there is no window to use)");
  if ((!options.mouse.empty() || !options.save_segments.empty()) && !options.automated())
    throw relievo::UsageError("--mouse and --save-segments need --frames or --screenshot");
  if (!options.mouse.empty() && options.mode != ViewMode::lineart)
    throw relievo::UsageError("--mouse needs --mode lineart");
  if (options.headless && (options.panel || !options.window_screenshot.empty()))
    throw relievo::UsageError("--headless has no window: --panel and --window-screenshot need one");
}

ViewOptions parse(int argc, char** argv) {
  ViewOptions options;
  RawOptions raw;
  CLI::App app{
      "relievo-view: relief mapping with the light on the mouse, volumetric stroke meshes, inverted-hull "
      "outline with toon shading, planar strokes, line art with its segments edited on the drawing, live "
      "parameters and vertex painting",
      "relievo-view"};
  app.set_version_flag("--version", std::string(RELIEVO_VERSION));
  add_display_options(app, options, raw);
  add_automation_options(app, options, raw);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::fputs(app.help().c_str(), stdout);
    std::exit(relievo::kExitSuccess);
  } catch (const CLI::CallForVersion&) {
    std::printf("relievo-view %s\n", RELIEVO_VERSION);
    std::exit(relievo::kExitSuccess);
  } catch (const CLI::ParseError& e) {
    throw relievo::UsageError(std::string(e.what()) + " (run with --help for usage)");
  }
  finish(options, raw);
  return options;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    relievo::view::run_viewer(parse(argc, argv));
  } catch (const relievo::Error& e) {
    std::fprintf(stderr, "relievo-view: error: %s\n", e.what());
    return e.exit_code();
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "relievo-view: error: out of memory\n");
    return relievo::kExitFailure;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "relievo-view: error: %s\n", e.what());
    return relievo::kExitFailure;
  }
  return relievo::kExitSuccess;
}
