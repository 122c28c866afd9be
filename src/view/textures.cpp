#include "view/textures.h"

#include <string>

#include "core/error.h"

namespace relievo::view {

namespace {

void upload(const Texture& texture, int width, int height, GLenum internal_format, GLenum format, GLenum type,
            const void* pixels, TextureOptions options) {
  if (width <= 0 || height <= 0) throw GlError("cannot upload an empty texture");
  glBindTexture(GL_TEXTURE_2D, texture.get());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GLint(internal_format), width, height, 0, format, type, pixels);
  const GLint filter = options.linear ? GL_LINEAR : GL_NEAREST;
  const GLint wrap = options.repeat ? GL_REPEAT : GL_CLAMP_TO_EDGE;
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap);
  glBindTexture(GL_TEXTURE_2D, 0);
  check_gl("uploading a " + std::to_string(width) + "x" + std::to_string(height) + " texture");
}

}  // namespace

void upload_texture(const Texture& texture, const Image<float>& image, TextureOptions options) {
  upload(texture, image.width, image.height, GL_R32F, GL_RED, GL_FLOAT, image.pixels.data(), options);
}

void upload_texture_levels(const Texture& texture, const std::vector<Image<float>>& levels, bool linear) {
  if (levels.empty() || levels.front().empty()) throw GlError("cannot upload an empty mip chain");
  glBindTexture(GL_TEXTURE_2D, texture.get());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  for (size_t level = 0; level < levels.size(); ++level)
    glTexImage2D(GL_TEXTURE_2D, GLint(level), GL_R32F, levels[level].width, levels[level].height, 0, GL_RED,
                 GL_FLOAT, levels[level].pixels.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 0);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, GLint(levels.size() - 1));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER,
                  linear ? GL_LINEAR_MIPMAP_LINEAR : GL_NEAREST_MIPMAP_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, linear ? GL_LINEAR : GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glBindTexture(GL_TEXTURE_2D, 0);
  check_gl("uploading a mip chain of " + std::to_string(levels.size()) + " levels");
}

void upload_texture_layers(const Texture& texture, const std::vector<std::vector<Image<float>>>& layers) {
  if (layers.empty() || layers.front().empty() || layers.front().front().empty())
    throw GlError("cannot upload an empty texture array");
  const size_t levels = layers.front().size();
  glBindTexture(GL_TEXTURE_2D_ARRAY, texture.get());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  for (size_t level = 0; level < levels; ++level) {
    const int w = layers.front()[level].width, h = layers.front()[level].height;
    glTexImage3D(GL_TEXTURE_2D_ARRAY, GLint(level), GL_R32F, w, h, GLsizei(layers.size()), 0, GL_RED,
                 GL_FLOAT, nullptr);
    for (size_t k = 0; k < layers.size(); ++k) {
      const Image<float>& image = layers[k].at(level);
      if (image.width != w || image.height != h) throw GlError("texture array layers differ in size");
      glTexSubImage3D(GL_TEXTURE_2D_ARRAY, GLint(level), 0, 0, GLint(k), w, h, 1, GL_RED, GL_FLOAT,
                      image.pixels.data());
    }
  }
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_BASE_LEVEL, 0);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAX_LEVEL, GLint(levels - 1));
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glBindTexture(GL_TEXTURE_2D_ARRAY, 0);
  check_gl("uploading a texture array of " + std::to_string(layers.size()) + " layers");
}

void upload_texture(const Texture& texture, const Image<glm::vec3>& image, TextureOptions options) {
  upload(texture, image.width, image.height, GL_RGB32F, GL_RGB, GL_FLOAT, image.pixels.data(), options);
}

void upload_texture(const Texture& texture, const Image<Rgba8>& image, TextureOptions options) {
  upload(texture, image.width, image.height, GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, image.pixels.data(),
         options);
}

}  // namespace relievo::view
