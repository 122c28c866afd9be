// EglContext: an OpenGL 3.3 core context without any window system (EGL on Mesa's surfaceless platform),
// made current on the calling thread with no default framebuffer: everything renders into framebuffer
// objects. relievo-view --headless uses it for automated runs on machines without an X display.
#pragma once

namespace relievo::view {

class EglContext {
 public:
  /// @throws GlError naming the EGL call that failed (no EGL, no surfaceless platform, no 3.3 core context).
  EglContext();
  ~EglContext();
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

 private:
  void* display_ = nullptr;
  void* context_ = nullptr;
};

}  // namespace relievo::view
