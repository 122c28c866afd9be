// texture: base-colour images of a model — decoding (PNG/JPEG through stb_image, from files beside the
// model or from memory), the mip chain, and sampling as a GPU does (wrap modes, bilinear filtering, mip
// level from the footprint of a pixel in texture space, sRGB decoded to linear).
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "mesh/mesh.h"

namespace relievo {

/// Images larger than this on either side are refused (a warning and the material's factor instead):
/// 16384² RGBA is 1 GiB decoded, beyond any sensible base-colour map.
inline constexpr int kMaxTextureSide = 16384;

/// A decoded image, or why there is none. Decoding never throws: a model with a broken texture still
/// paints, in its material's colour.
struct DecodedTexture {
  Image<glm::u8vec4> image;  ///< RGBA8 as stored (RGB sRGB-encoded, alpha linear); empty on failure
  std::string problem;       ///< empty on success, else one line saying why (for load warnings)
  bool ok() const { return problem.empty(); }
};

/// Decodes PNG or JPEG bytes (anything stb_image reads) to RGBA8. Fails (problem set) on undecodable
/// bytes and on images larger than kMaxTextureSide on a side, which are rejected from the header
/// before any pixel is decoded.
DecodedTexture decode_texture(const uint8_t* data, size_t size);

/// The reason a texture reference from a model file may not be opened, or "" when it may: references
/// must be relative paths inside `folder` (the model's or the .mtl's folder) — no absolute paths, no
/// ".." component, no URI scheme — and name an existing regular file.
std::string texture_path_problem(const std::filesystem::path& folder, const std::string& reference);

/// Reads and decodes `reference` relative to `folder` after texture_path_problem accepts it; a missing,
/// refused, unreadable or undecodable file gives a problem naming the reference.
DecodedTexture read_texture_file(const std::filesystem::path& folder, const std::string& reference);

/// Fills texture->mips with levels 1, 2, … down to 1×1: each texel the mean, in linear light, of the
/// 2×2 texels above it (an odd side's last row or column joins its neighbour's box), re-encoded to sRGB.
void build_mips(MeshTexture* texture);

/// The linear value of an 8-bit sRGB-encoded channel (IEC 61966-2-1).
float srgb8_to_linear(uint8_t value);

/// Samples one material's base-colour texture. Holds pointers into the texture: it must outlive the
/// sampler. A texture without mips gets a chain of the sampler's own (built once, at construction).
class TextureSampler {
 public:
  TextureSampler(const MeshTexture& texture, const MeshMaterial& material);

  /// The linear RGBA colour at texture coordinate uv (before the material's KHR_texture_transform),
  /// filtered over the footprint of one pixel: duv_dx, duv_dy are the texture coordinates' changes per
  /// pixel step right and down. The level of detail is log2 of the longer footprint axis in texels
  /// (OpenGL's ρ); magnified texels use the material's mag filter, minified ones blend the two nearest
  /// levels (trilinear), each read with the min filter. Wraps per the material; NaN reads as 0.
  glm::vec4 sample(glm::vec2 uv, glm::vec2 duv_dx, glm::vec2 duv_dy) const;

  /// Texture coordinates after the material's transform (the point sample() reads).
  glm::vec2 transformed(glm::vec2 uv) const { return linear_ * uv + offset_; }

 private:
  glm::vec4 level_sample(int level, glm::vec2 uv, TextureFilter filter) const;

  std::vector<const Image<glm::u8vec4>*> levels_;
  std::vector<Image<glm::u8vec4>> own_mips_;
  glm::mat2 linear_{1.0f};
  glm::vec2 offset_{0.0f};
  TextureWrap wrap_s_, wrap_t_;
  TextureFilter mag_, min_;
};

}  // namespace relievo
