// RenderTarget: an off-screen framebuffer (RGBA8 colour texture + 24-bit depth) the scene is drawn into.
// Screenshots read it back, so they never depend on the window system's front buffer (hidden windows,
// overlapping windows) and never contain the parameter panel.
#pragma once

#include <glm/glm.hpp>

#include "core/image.h"
#include "core/png.h"
#include "view/gl_objects.h"

namespace relievo::view {

class RenderTarget {
 public:
  /// Resizes the attachments when the size changed. @throws GlError when the framebuffer is incomplete.
  void resize(glm::ivec2 size);
  glm::ivec2 size() const { return size_; }
  /// Binds the framebuffer for drawing and sets the viewport to the whole target.
  void bind() const;
  /// Copies the colour into the window's framebuffer at `origin` (pixels, origin bottom-left).
  void blit_to_window(glm::ivec2 origin) const;
  /// Reads the colour back, rows top to bottom as images are. @throws GlError.
  Image<Rgb8> read_rgb() const;
  /// Reads the window's back buffer (what the next swap shows, panel included), `size` pixels.
  static Image<Rgb8> read_window(glm::ivec2 size);

 private:
  glm::ivec2 size_{0};
  Framebuffer framebuffer_;
  Texture color_;
  Renderbuffer depth_;
};

}  // namespace relievo::view
