// The one place OpenGL is included: core-profile prototypes straight from the system libGL (GLVND), no
// loader. Every other view file includes this header instead of a GL header of its own.
#pragma once

#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>

#include <string>

namespace relievo::view {

/// Throws GlError("<what>: GL error 0x...") when glGetError reports one; clears every pending error.
void check_gl(const std::string& what);

}  // namespace relievo::view
