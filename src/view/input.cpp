#include "view/input.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace relievo::view {

Input::Input(GLFWwindow* window) : window_(window) {
  glfwSetWindowUserPointer(window, this);
  glfwSetKeyCallback(window, on_key);
  glfwSetScrollCallback(window, on_scroll);
}

void Input::on_key(GLFWwindow* window, int key, int, int action, int) {
  auto* self = static_cast<Input*>(glfwGetWindowUserPointer(window));
  if (self != nullptr && action == GLFW_PRESS) self->keys_.push_back(key);
}

void Input::on_scroll(GLFWwindow* window, double, double y) {
  auto* self = static_cast<Input*>(glfwGetWindowUserPointer(window));
  if (self != nullptr) self->scroll_ += float(y);
}

FrameInput Input::next(glm::vec2 cursor) {
  FrameInput in;
  in.cursor = cursor;
  in.left = glfwGetMouseButton(window_, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
  in.right = glfwGetMouseButton(window_, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
  in.left_pressed = in.left && !last_left_;
  in.left_released = !in.left && last_left_;
  in.shift = glfwGetKey(window_, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS ||
             glfwGetKey(window_, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS;
  in.control = glfwGetKey(window_, GLFW_KEY_LEFT_CONTROL) == GLFW_PRESS ||
               glfwGetKey(window_, GLFW_KEY_RIGHT_CONTROL) == GLFW_PRESS;
  if (!first_ && (in.left || in.right)) in.drag = cursor - last_cursor_;
  in.scroll = scroll_;
  in.keys.swap(keys_);
  keys_.clear();
  scroll_ = 0.0f;
  last_cursor_ = cursor;
  last_left_ = in.left;
  first_ = false;
  return in;
}

}  // namespace relievo::view
