// relievo-view: the interactive relit viewer (src/view). Parses the command line and maps every failure
// to a one-line message and the exit codes of `relievo`: 0 success, 1 usage error, 2 bad input, 3 any
// other failure (GL included).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <new>

#include "core/error.h"
#include "view/viewer.h"

namespace {

relievo::view::ViewOptions parse(int argc, char** argv) {
  using namespace relievo::view;
  ViewOptions options;
  std::string input, mode, size, yaw, pitch, tilt;
  std::vector<std::string> paint;
  CLI::App app{
      "relievo-view: relief mapping with the light on the mouse, volumetric stroke meshes, inverted-hull "
      "outline with toon shading, planar strokes, live parameters and vertex painting",
      "relievo-view"};
  app.set_version_flag("--version", std::string(RELIEVO_VERSION));
  app.add_option("input", input,
                 "A model file (OBJ, PLY, OFF, STL, glTF/GLB) or a `relievo generate` output folder")
      ->required();
  app.add_option("--mode", mode,
                 "model | relief | mesh | strokes (default: relief for a folder, model for a model)");
  app.add_option(
      "--light", options.light,
      "x,y[,z]: light offset from the canvas centre in canvas widths (x right, y up), z above the canvas; "
      "as `relievo generate --light`");
  app.add_option("--size", size, "WxH framebuffer size in pixels (default 1280x800)");
  app.add_option("--frames", options.frames, "Render N frames, write the outputs and exit")
      ->check(CLI::Range(1, 100000));
  app.add_option("--screenshot", options.screenshot, "Write the last frame as PNG (implies --frames 1)");
  app.add_option("--stats", options.stats, "Frame-time JSON (default: the screenshot path with .json)");
  app.add_option("--window-screenshot", options.window_screenshot,
                 "Write the whole window, panel included, as PNG (with --panel)");
  app.add_flag("--side-by-side", options.side_by_side, "The outlined model beside its relief");
  app.add_flag("--panel", options.panel, "Show the parameter panel in automated runs");
  app.add_flag("--headless", options.headless,
               "Automated runs without an X display: an EGL surfaceless context, no window or panel");
  app.add_option("--material", options.material, "oil | clay | bronze | stone material preset");
  app.add_option("--shading", options.shading, "Model shading: toon | lambert | colors");
  app.add_flag("--no-shadows", options.no_shadows, "Relief: self-shadowing off");
  app.add_flag("--moving-light", options.moving_light,
               "Automated runs: the light circles the canvas over the frames");
  app.add_option("--regenerate", options.regenerate_runs,
                 "Automated runs: regenerate N more times after the frames, timing request → first frame")
      ->check(CLI::Range(0, 1000));
  app.add_flag("--silhouette-only", options.silhouette_only, "Model: outline only on the outer silhouette");
  app.add_flag("--constant-width", options.constant_width, "Model: outline width constant with distance");
  app.add_option("--paint", paint, "Automated runs: a brush dab at pixel x,y in model mode (repeatable)");
  app.add_option(
      "--brush", options.brush,
      "Brush of --paint: MODE[,RADIUS[,STRENGTH]], MODE add | erase | smooth, RADIUS a fraction of the "
      "model's radius (default add,0.15,0.5)");
  app.add_option("--save", options.save,
                 "Automated runs: save the painted model (.ply or .glb) after the frames");
  app.add_option("--yaw", yaw,
                 "Canvas camera yaw, degrees, as `relievo generate --yaw` (model view, regenerate)");
  app.add_option("--pitch", pitch, "Canvas camera pitch, degrees, as `relievo generate --pitch`");
  app.add_option("--tilt", tilt, "yaw,pitch degrees: turn the relief and mesh views (default: straight on)");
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
  options.input = input;
  if (!mode.empty()) options.mode = parse_mode(mode);
  if (!size.empty()) options.size = parse_size(size);
  if (!options.light.empty()) parse_light(options.light, 0.0f);  // reject bad syntax before opening a window
  for (const std::string& point : paint) options.paint.push_back(parse_point(point));
  if (!options.brush.empty()) parse_brush(options.brush, {});
  if (options.headless && !options.automated())
    throw relievo::UsageError("--headless needs --frames or --screenshot (there is no window to use)");
  if (options.headless && (options.panel || !options.window_screenshot.empty()))
    throw relievo::UsageError("--headless has no window: --panel and --window-screenshot need one");
  const auto angle = [](const std::string& text, const char* name) {
    try {
      size_t used = 0;
      const float v = std::stof(text, &used);
      if (used != text.size()) throw std::invalid_argument(text);
      return v;
    } catch (const std::exception&) {
      throw relievo::UsageError(std::string(name) + " '" + text + "' is not a number");
    }
  };
  if (!yaw.empty()) options.yaw = angle(yaw, "--yaw");
  if (!pitch.empty()) options.pitch = angle(pitch, "--pitch");
  if (!tilt.empty()) options.tilt = parse_point(tilt, "--tilt");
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
