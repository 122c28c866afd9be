// Uploading Image<T> grids into 2-D textures. Row 0 of the image (its top) becomes texture row t = 0, so a
// shader samples image pixel (x, y) at uv = ((x + 0.5) / W, (y + 0.5) / H).
#pragma once

#include <glm/glm.hpp>
#include <vector>

#include "core/image.h"
#include "core/png.h"
#include "view/gl_objects.h"

namespace relievo::view {

struct TextureOptions {
  bool linear = true;   ///< bilinear filtering, else nearest
  bool repeat = false;  ///< wrap, else clamp to edge
};

/// R32F.
void upload_texture(const Texture& texture, const Image<float>& image, TextureOptions options = {});
/// R32F with explicit mip levels (levels[L] is level L, each ⌊half⌋ the size of the last (at least 1), as
/// many as given), clamped to the edge. Nearest filtering (for texelFetch), or with `linear` trilinear:
/// textureLod at level λ is bilinear within levels ⌊λ⌋ and ⌊λ⌋ + 1 and linear between them.
void upload_texture_levels(const Texture& texture, const std::vector<Image<float>>& levels,
                           bool linear = false);
/// An R32F 2-D array texture with explicit mip levels: layers[k][L] is level L of layer k, every layer with
/// the same sizes (as upload_texture_levels); nearest filtering, for texelFetch.
void upload_texture_layers(const Texture& texture, const std::vector<std::vector<Image<float>>>& layers);
/// RGB32F (normals, linear colours).
void upload_texture(const Texture& texture, const Image<glm::vec3>& image, TextureOptions options = {});
/// RGBA8.
void upload_texture(const Texture& texture, const Image<Rgba8>& image, TextureOptions options = {});

}  // namespace relievo::view
