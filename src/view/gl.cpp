#include "view/gl.h"

#include <cstdio>

#include "core/error.h"

namespace relievo::view {

void check_gl(const std::string& what) {
  GLenum first = glGetError();
  if (first == GL_NO_ERROR) return;
  while (glGetError() != GL_NO_ERROR) {
  }
  char code[16];
  std::snprintf(code, sizeof code, "0x%04x", unsigned(first));
  throw GlError(what + ": GL error " + code);
}

}  // namespace relievo::view
