#include "view/render_target.h"

#include <algorithm>

#include "core/error.h"

namespace relievo::view {

void RenderTarget::resize(glm::ivec2 size) {
  size = glm::max(size, glm::ivec2(1));
  if (size == size_) return;
  size_ = size;
  glBindTexture(GL_TEXTURE_2D, color_.get());
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, size.x, size.y, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glBindRenderbuffer(GL_RENDERBUFFER, depth_.get());
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, size.x, size.y);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.get());
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, color_.get(), 0);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_.get());
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (status != GL_FRAMEBUFFER_COMPLETE)
    throw GlError("off-screen framebuffer " + std::to_string(size.x) + "x" + std::to_string(size.y) +
                  " is incomplete (status " + std::to_string(status) + ")");
  check_gl("creating the off-screen framebuffer");
}

void RenderTarget::bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.get());
  glViewport(0, 0, size_.x, size_.y);
}

void RenderTarget::blit_to_window(glm::ivec2 origin) const {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_.get());
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  glBlitFramebuffer(0, 0, size_.x, size_.y, origin.x, origin.y, origin.x + size_.x, origin.y + size_.y,
                    GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

namespace {

Image<Rgb8> read_bound(glm::ivec2 size) {
  Image<Rgb8> image(size.x, size.y);
  std::vector<Rgb8> rows(image.pixels.size());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, size.x, size.y, GL_RGB, GL_UNSIGNED_BYTE, rows.data());
  check_gl("reading the screenshot back");
  // GL rows run bottom to top.
  for (int y = 0; y < size.y; ++y)
    std::copy_n(rows.begin() + ptrdiff_t(size_t(size.y - 1 - y) * size_t(size.x)), size.x,
                image.pixels.begin() + ptrdiff_t(size_t(y) * size_t(size.x)));
  return image;
}

}  // namespace

Image<Rgb8> RenderTarget::read_rgb() const {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_.get());
  Image<Rgb8> image = read_bound(size_);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  return image;
}

Image<Rgb8> RenderTarget::read_window(glm::ivec2 size) {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  glReadBuffer(GL_BACK);
  return read_bound(glm::max(size, glm::ivec2(1)));
}

}  // namespace relievo::view
