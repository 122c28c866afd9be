// Input: mouse and keyboard events of one window gathered per frame (GLFW callbacks for keys and the
// wheel, polling for the cursor and buttons). Installed before the GUI, whose backend chains to them.
#pragma once

#include <glm/glm.hpp>
#include <vector>

struct GLFWwindow;

namespace relievo::view {

struct FrameInput {
  glm::vec2 cursor{0.0f};  ///< framebuffer pixels, origin top-left
  glm::vec2 drag{0.0f};    ///< cursor motion since the last frame while a button is held
  bool left = false;       ///< buttons held
  bool right = false;
  bool left_pressed = false;   ///< went down this frame
  bool left_released = false;  ///< went up this frame
  bool shift = false, control = false;
  float scroll = 0.0f;    ///< wheel steps this frame
  std::vector<int> keys;  ///< GLFW key codes pressed this frame
};

class Input {
 public:
  explicit Input(GLFWwindow* window);
  /// Collects this frame's input (after glfwPollEvents); `cursor` in framebuffer pixels.
  FrameInput next(glm::vec2 cursor);

 private:
  static void on_key(GLFWwindow* window, int key, int scancode, int action, int mods);
  static void on_scroll(GLFWwindow* window, double x, double y);

  GLFWwindow* window_;
  std::vector<int> keys_;
  float scroll_ = 0.0f;
  glm::vec2 last_cursor_{0.0f};
  bool last_left_ = false;
  bool first_ = true;
};

}  // namespace relievo::view
