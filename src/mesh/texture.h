// texture: base-colour images of a model — decoding (PNG/JPEG through stb_image, from files beside the
// model or from memory), the mip chain and its levels decoded to linear light, and sampling as a GPU does
// (wrap modes, bilinear filtering, mip level from the footprint of a pixel in texture space), one point
// at a time or a span of points in SIMD lanes (texture_sampler.cpp).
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
/// 2×2 texels above it (an odd side's last row or column joins its neighbour's box), re-encoded to sRGB;
/// and texture->linear_levels with the image and those mips decoded to linear light, which is what the
/// sampler reads. A data texture (color false, e.g. a normal map) is averaged and decoded as value / 255.
void build_mips(MeshTexture* texture);

/// Levels 0, 1, … of `texture` decoded to linear RGBA (colour RGB through srgb8_to_linear, data RGB and
/// alpha / 255): its
/// image, then its mips, or a chain built here when it has none. Empty for an empty image.
std::vector<Image<glm::vec4>> linear_chain(const MeshTexture& texture);

/// The linear value of an 8-bit sRGB-encoded channel (IEC 61966-2-1).
float srgb8_to_linear(uint8_t value);

/// Texture coordinates and their changes per pixel step for `count` samples, one array per component
/// (each holds `count` values).
struct TexcoordSpan {
  size_t count = 0;
  const float* u = nullptr;  ///< texture coordinates (before the material's transform)
  const float* v = nullptr;
  const float* du_dx = nullptr;  ///< change per pixel step right
  const float* dv_dx = nullptr;
  const float* du_dy = nullptr;  ///< change per pixel step down
  const float* dv_dy = nullptr;
};

/// Samples one material's base-colour texture. Holds pointers into the texture's linear levels: the
/// texture must outlive the sampler. A texture without them (no build_mips) gets a chain of the
/// sampler's own, built once at construction.
class TextureSampler {
 public:
  /// @throws InputError when texture.image is empty
  TextureSampler(const MeshTexture& texture, const MeshMaterial& material);

  /// The linear RGBA colour at texture coordinate uv (before the material's KHR_texture_transform),
  /// filtered over the footprint of one pixel: duv_dx, duv_dy are the texture coordinates' changes per
  /// pixel step right and down. The level of detail is log2 of the longer footprint axis in texels
  /// (OpenGL's ρ); magnified texels use the material's mag filter, minified ones blend the two nearest
  /// levels (trilinear), each read with the min filter. Wraps per the material; NaN reads as 0.
  glm::vec4 sample(glm::vec2 uv, glm::vec2 duv_dx, glm::vec2 duv_dy) const;

  /// sample() at every point of `span`, into out[0, span.count): the same values bit for bit, computed
  /// four at a time in SIMD lanes (the one-point form is this with a span of one). Points in a row of
  /// pixels are cheapest: the next row's texels are prefetched along the way.
  void sample(const TexcoordSpan& span, glm::vec4* out) const;

  /// Texture coordinates after the material's transform (the point sample() reads).
  glm::vec2 transformed(glm::vec2 uv) const { return linear_ * uv + offset_; }

 private:
  struct Level {  // one level of linear texels, row-major
    const glm::vec4* texels;
    size_t width;
    float width_texels, height_texels;  // the size as the lane arithmetic uses it
  };
  struct LanePlan;  // where a group of four samples reads (texture_sampler.cpp)

  /// Plans the reads of `count` ≤ 4 samples, whose six components lanes[0..5] point to (u, v, du_dx,
  /// dv_dx, du_dy, dv_dy; `count` values each), then reads and blends them into out[0, count).
  void plan_lanes(const float* const lanes[6], size_t count, LanePlan* plan) const;
  void read_lanes(const LanePlan& plan, glm::vec4* out) const;

  std::vector<Image<glm::vec4>> own_levels_;  // when the texture has no linear levels of its own
  std::vector<Level> levels_;                 // levels 0, 1, …
  glm::mat2 linear_{1.0f};
  glm::vec2 offset_{0.0f};
  TextureWrap wrap_s_, wrap_t_;
  TextureFilter mag_, min_;
};

}  // namespace relievo
