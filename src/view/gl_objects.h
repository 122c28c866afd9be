// Move-only owners of OpenGL names (buffers, vertex arrays, textures, framebuffers, renderbuffers):
// the name is deleted when its owner goes out of scope. They need a current context for their whole life.
#pragma once

#include <utility>

#include "view/gl.h"

namespace relievo::view {

/// One GL object name with its delete function. Kind is one of the tag types below.
template <class Kind>
class GlName {
 public:
  GlName() { Kind::create(&name_); }
  ~GlName() {
    if (name_ != 0) Kind::destroy(&name_);
  }
  GlName(GlName&& other) noexcept : name_(std::exchange(other.name_, 0)) {}
  GlName& operator=(GlName&& other) noexcept {
    if (this != &other) {
      if (name_ != 0) Kind::destroy(&name_);
      name_ = std::exchange(other.name_, 0);
    }
    return *this;
  }
  GlName(const GlName&) = delete;
  GlName& operator=(const GlName&) = delete;

  GLuint get() const { return name_; }

 private:
  GLuint name_ = 0;
};

struct BufferKind {
  static void create(GLuint* n) { glGenBuffers(1, n); }
  static void destroy(GLuint* n) { glDeleteBuffers(1, n); }
};
struct VertexArrayKind {
  static void create(GLuint* n) { glGenVertexArrays(1, n); }
  static void destroy(GLuint* n) { glDeleteVertexArrays(1, n); }
};
struct TextureKind {
  static void create(GLuint* n) { glGenTextures(1, n); }
  static void destroy(GLuint* n) { glDeleteTextures(1, n); }
};
struct FramebufferKind {
  static void create(GLuint* n) { glGenFramebuffers(1, n); }
  static void destroy(GLuint* n) { glDeleteFramebuffers(1, n); }
};
struct RenderbufferKind {
  static void create(GLuint* n) { glGenRenderbuffers(1, n); }
  static void destroy(GLuint* n) { glDeleteRenderbuffers(1, n); }
};

using Buffer = GlName<BufferKind>;
using VertexArray = GlName<VertexArrayKind>;
using Texture = GlName<TextureKind>;
using Framebuffer = GlName<FramebufferKind>;
using Renderbuffer = GlName<RenderbufferKind>;

}  // namespace relievo::view
