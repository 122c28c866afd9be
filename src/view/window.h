// Window: a GLFW window with an OpenGL 3.3 core context made current on the calling thread — or, headless,
// only a context (EGL surfaceless, egl_context.h) with no window, no input and no default framebuffer. The
// only owner of GLFW initialisation (glfwInit in the constructor, glfwTerminate in the destructor).
#pragma once

#include <glm/glm.hpp>
#include <memory>
#include <string>

#include "view/egl_context.h"

struct GLFWwindow;

namespace relievo::view {

struct WindowSettings {
  int width = 1280;  ///< framebuffer width, pixels
  int height = 800;  ///< framebuffer height, pixels
  std::string title = "relievo-view";
  bool visible = true;    ///< false for automated runs: rendering goes to framebuffer objects anyway
  bool vsync = true;      ///< swap interval 1; automated runs turn it off to measure frame times
  bool headless = false;  ///< EGL surfaceless context, no window (needs no X display)
};

class Window {
 public:
  /// @throws GlError when GLFW cannot start (no X display: run under xvfb-run) or the context fails.
  explicit Window(const WindowSettings& settings);
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  /// The GLFW window; null when headless.
  GLFWwindow* handle() const { return window_; }
  bool headless() const { return headless_ != nullptr; }
  bool should_close() const;
  void request_close();
  void swap_buffers();
  void poll_events();
  /// Framebuffer size in pixels (may differ from the window size on high-DPI screens; headless: the size
  /// asked for).
  glm::ivec2 framebuffer_size() const;
  /// Cursor position in framebuffer pixels, origin top-left.
  glm::vec2 cursor() const;
  /// The context's GL_RENDERER and GL_VERSION strings, e.g. "llvmpipe (LLVM 15.0.6, 256 bits) / 4.5 (Core
  /// Profile) Mesa".
  std::string renderer() const;

 private:
  GLFWwindow* window_ = nullptr;
  std::unique_ptr<EglContext> headless_;
  glm::ivec2 headless_size_{0};
};

}  // namespace relievo::view
