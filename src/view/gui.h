// Gui: the Dear ImGui context with its GLFW and OpenGL 3 backends, for one window. Create it after the
// window's Input so the backend chains to the viewer's callbacks.
#pragma once

struct GLFWwindow;

namespace relievo::view {

class Gui {
 public:
  /// @throws GlError when a backend does not start.
  explicit Gui(GLFWwindow* window);
  ~Gui();
  Gui(const Gui&) = delete;
  Gui& operator=(const Gui&) = delete;

  void begin_frame();
  /// Draws the frame's widgets into the window's framebuffer.
  void end_frame();
  /// The cursor is over a widget (the scene should ignore the mouse).
  bool wants_mouse() const;
  bool wants_keyboard() const;
};

}  // namespace relievo::view
