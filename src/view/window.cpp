#include "view/window.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>

#include "core/error.h"
#include "view/gl.h"

namespace relievo::view {

namespace {

// GLFW reports failures through a callback; the message is kept for the GlError that follows.
std::string& last_glfw_error() {
  static std::string message;
  return message;
}

void on_glfw_error(int code, const char* description) {
  last_glfw_error() =
      std::string(description ? description : "unknown") + " (GLFW error " + std::to_string(code) + ")";
}

std::string glfw_failure(const std::string& what) {
  const std::string reason = last_glfw_error().empty() ? std::string("no reason given") : last_glfw_error();
  return what + ": " + reason;
}

}  // namespace

Window::Window(const WindowSettings& settings) {
  if (settings.headless) {
    headless_ = std::make_unique<EglContext>();
    headless_size_ = {settings.width, settings.height};
    if (glGetString(GL_VERSION) == nullptr) throw GlError("the headless OpenGL context does not answer");
    return;
  }
  glfwSetErrorCallback(on_glfw_error);
  if (glfwInit() != GLFW_TRUE)
    throw GlError(glfw_failure("cannot start GLFW (an X display is needed: run under xvfb-run -a)"));
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_VISIBLE, settings.visible ? GLFW_TRUE : GLFW_FALSE);
  glfwWindowHint(GLFW_SAMPLES, 0);
  window_ = glfwCreateWindow(settings.width, settings.height, settings.title.c_str(), nullptr, nullptr);
  if (window_ == nullptr) {
    const std::string message = glfw_failure("cannot create an OpenGL 3.3 core window");
    glfwTerminate();
    throw GlError(message);
  }
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(settings.vsync ? 1 : 0);
  if (glGetString(GL_VERSION) == nullptr) {
    glfwDestroyWindow(window_);
    glfwTerminate();
    throw GlError("the OpenGL context does not answer (glGetString failed)");
  }
}

Window::~Window() {
  if (headless_) return;
  if (window_ != nullptr) glfwDestroyWindow(window_);
  glfwTerminate();
}

bool Window::should_close() const {
  return !headless_ && glfwWindowShouldClose(window_) == GLFW_TRUE;
}

void Window::request_close() {
  if (!headless_) glfwSetWindowShouldClose(window_, GLFW_TRUE);
}

void Window::swap_buffers() {
  if (!headless_) glfwSwapBuffers(window_);
}

void Window::poll_events() {
  if (!headless_) glfwPollEvents();
}

glm::ivec2 Window::framebuffer_size() const {
  if (headless_) return headless_size_;
  glm::ivec2 size(0);
  glfwGetFramebufferSize(window_, &size.x, &size.y);
  return size;
}

glm::vec2 Window::cursor() const {
  if (headless_) return glm::vec2(0.0f);
  double x = 0.0, y = 0.0;
  glfwGetCursorPos(window_, &x, &y);
  int window_w = 1, window_h = 1;
  glfwGetWindowSize(window_, &window_w, &window_h);
  const glm::ivec2 fb = framebuffer_size();
  return {float(x) * float(fb.x) / float(std::max(window_w, 1)),
          float(y) * float(fb.y) / float(std::max(window_h, 1))};
}

std::string Window::renderer() const {
  const auto* name = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  return std::string(name ? name : "?") + " / " + (version ? version : "?");
}

}  // namespace relievo::view
