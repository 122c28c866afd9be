// Window: a GLFW window with an OpenGL 3.3 core context made current on the calling thread. The only
// owner of GLFW initialisation (glfwInit in the constructor, glfwTerminate in the destructor).
#pragma once

#include <glm/glm.hpp>
#include <string>

struct GLFWwindow;

namespace relievo::view {

struct WindowSettings {
  int width = 1280;  ///< framebuffer width, pixels
  int height = 800;  ///< framebuffer height, pixels
  std::string title = "relievo-view";
  bool visible = true;  ///< false for automated runs: rendering goes to framebuffer objects anyway
  bool vsync = true;    ///< swap interval 1; automated runs turn it off to measure frame times
};

class Window {
 public:
  /// @throws GlError when GLFW cannot start (no X display: run under xvfb-run) or the context fails.
  explicit Window(const WindowSettings& settings);
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  GLFWwindow* handle() const { return window_; }
  bool should_close() const;
  void request_close();
  void swap_buffers();
  void poll_events();
  /// Framebuffer size in pixels (may differ from the window size on high-DPI screens).
  glm::ivec2 framebuffer_size() const;
  /// Cursor position in framebuffer pixels, origin top-left.
  glm::vec2 cursor() const;
  /// The context's GL_RENDERER and GL_VERSION strings, e.g. "llvmpipe (LLVM 15.0.6, 256 bits) / 4.5 (Core
  /// Profile) Mesa".
  std::string renderer() const;

 private:
  GLFWwindow* window_ = nullptr;
};

}  // namespace relievo::view
