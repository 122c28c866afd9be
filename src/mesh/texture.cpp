#include "mesh/texture.h"

#include <stb_image.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <limits>
#include <system_error>

namespace relievo {

namespace {

using Texel = glm::u8vec4;

struct SrgbTables {
  std::array<float, 256> to_linear{};
  std::array<float, 255> thresholds{};  // linear value halfway (in sRGB) between code k and k + 1
  SrgbTables() {
    const auto decode = [](double s) { return s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4); };
    for (int k = 0; k < 256; ++k) to_linear[size_t(k)] = float(decode(k / 255.0));
    for (int k = 0; k < 255; ++k) thresholds[size_t(k)] = float(decode((k + 0.5) / 255.0));
  }
  // Encoding by table look-up rounds exactly as rounding the sRGB curve's value would.
  uint8_t encode(float linear) const {
    return uint8_t(std::upper_bound(thresholds.begin(), thresholds.end(), linear) - thresholds.begin());
  }
};

const SrgbTables& srgb_tables() {
  static const SrgbTables tables;
  return tables;
}

std::string size_text(int w, int h) {
  return std::to_string(w) + "x" + std::to_string(h);
}

// The linear value of a texel: colour RGB through the sRGB curve, data and alpha as value / 255.
glm::vec4 linear_texel(const Texel& c, bool color) {
  const SrgbTables& t = srgb_tables();
  constexpr float k = 1.0f / 255.0f;
  if (!color) return {float(c.r) * k, float(c.g) * k, float(c.b) * k, float(c.a) * k};
  return {t.to_linear[c.r], t.to_linear[c.g], t.to_linear[c.b], float(c.a) * k};
}

uint8_t unorm8(float value) {
  return uint8_t(std::lround(std::clamp(value, 0.0f, 1.0f) * 255.0f));
}

// One level of the chain: each texel averages the 2×2 box above it in linear light; an odd side's last
// texel takes in the extra row or column so that every texel of the level above counts.
Image<Texel> halve(const Image<Texel>& src, bool color) {
  const SrgbTables& t = srgb_tables();
  const int w = std::max(1, src.width / 2), h = std::max(1, src.height / 2);
  Image<Texel> dst(w, h);
  for (int y = 0; y < h; ++y) {
    const int y0 = std::min(2 * y, src.height - 1);
    const int y1 = (y == h - 1) ? src.height - 1 : std::min(2 * y + 1, src.height - 1);
    for (int x = 0; x < w; ++x) {
      const int x0 = std::min(2 * x, src.width - 1);
      const int x1 = (x == w - 1) ? src.width - 1 : std::min(2 * x + 1, src.width - 1);
      glm::vec4 sum(0.0f);
      int count = 0;
      for (int sy = y0; sy <= y1; ++sy)
        for (int sx = x0; sx <= x1; ++sx) {
          sum += linear_texel(src(sx, sy), color);
          ++count;
        }
      sum /= float(count);
      dst(x, y) = color ? Texel(t.encode(sum.r), t.encode(sum.g), t.encode(sum.b), unorm8(sum.a))
                        : Texel(unorm8(sum.r), unorm8(sum.g), unorm8(sum.b), unorm8(sum.a));
    }
  }
  return dst;
}

std::vector<Image<Texel>> mip_chain(const Image<Texel>& base, bool color) {
  std::vector<Image<Texel>> levels;
  const Image<Texel>* above = &base;
  while (above->width > 1 || above->height > 1) {
    levels.push_back(halve(*above, color));
    above = &levels.back();
  }
  return levels;
}

Image<glm::vec4> linear_level(const Image<Texel>& level, bool color) {
  Image<glm::vec4> linear(level.width, level.height);
  std::transform(level.pixels.begin(), level.pixels.end(), linear.pixels.begin(),
                 [color](const Texel& c) { return linear_texel(c, color); });
  return linear;
}

std::vector<Image<glm::vec4>> linear_levels_of(const Image<Texel>& base, const std::vector<Image<Texel>>& mips,
                                               bool color) {
  std::vector<Image<glm::vec4>> levels;
  levels.reserve(mips.size() + 1);
  levels.push_back(linear_level(base, color));
  for (const Image<Texel>& level : mips) levels.push_back(linear_level(level, color));
  return levels;
}

}  // namespace

float srgb8_to_linear(uint8_t value) {
  return srgb_tables().to_linear[value];
}

DecodedTexture decode_texture(const uint8_t* data, size_t size) {
  DecodedTexture result;
  if (data == nullptr || size == 0) {
    result.problem = "empty image data";
    return result;
  }
  if (size > size_t(std::numeric_limits<int>::max())) {
    result.problem = "image data too large";
    return result;
  }
  int w = 0, h = 0, channels = 0;
  if (!stbi_info_from_memory(data, int(size), &w, &h, &channels)) {
    const char* reason = stbi_failure_reason();
    result.problem = std::string("not a decodable PNG or JPEG image") + (reason ? std::string(" (") + reason + ")" : "");
    return result;
  }
  if (w > kMaxTextureSide || h > kMaxTextureSide) {
    result.problem = "image is " + size_text(w, h) + ", larger than the " + size_text(kMaxTextureSide, kMaxTextureSide) +
                     " limit";
    return result;
  }
  stbi_uc* pixels = stbi_load_from_memory(data, int(size), &w, &h, &channels, 4);
  if (pixels == nullptr || w <= 0 || h <= 0) {
    const char* reason = stbi_failure_reason();
    if (pixels) stbi_image_free(pixels);
    result.problem = std::string("image data could not be decoded") + (reason ? std::string(" (") + reason + ")" : "");
    return result;
  }
  result.image.reset(w, h);
  std::copy(pixels, pixels + size_t(w) * size_t(h) * 4, reinterpret_cast<uint8_t*>(result.image.pixels.data()));
  stbi_image_free(pixels);
  return result;
}

std::string texture_path_problem(const std::filesystem::path& folder, const std::string& reference) {
  namespace fs = std::filesystem;
  if (reference.empty()) return "empty texture path";
  if (reference.find(':') != std::string::npos && reference.find("://") != std::string::npos)
    return "texture '" + reference + "' is a URL; only files beside the model are read";
  const fs::path path(reference);
  if (path.is_absolute() || path.has_root_name() || path.has_root_directory() || reference.front() == '/' ||
      reference.front() == '\\')
    return "texture '" + reference + "' is an absolute path; only files inside the model's folder are read";
  for (const fs::path& part : path)
    if (part == "..") return "texture '" + reference + "' leaves the model's folder (\"..\"); refused";
  std::error_code error;
  const fs::path full = folder / path;
  const fs::file_status status = fs::status(full, error);
  if (error || !fs::exists(status)) return "texture '" + reference + "' not found (" + full.string() + ")";
  if (!fs::is_regular_file(status)) return "texture '" + reference + "' is not a regular file";
  return {};
}

DecodedTexture read_texture_file(const std::filesystem::path& folder, const std::string& reference) {
  DecodedTexture result;
  result.problem = texture_path_problem(folder, reference);
  if (!result.ok()) return result;
  std::ifstream in(folder / reference, std::ios::binary);
  std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!in.good() && !in.eof()) {
    result.problem = "texture '" + reference + "' could not be read";
    return result;
  }
  result = decode_texture(bytes.data(), bytes.size());
  if (!result.ok()) result.problem = "texture '" + reference + "': " + result.problem;
  return result;
}

void build_mips(MeshTexture* texture) {
  texture->mips.clear();
  texture->linear_levels.clear();
  if (texture->image.empty()) return;
  texture->mips = mip_chain(texture->image, texture->color);
  texture->linear_levels = linear_levels_of(texture->image, texture->mips, texture->color);
}

std::vector<Image<glm::vec4>> linear_chain(const MeshTexture& texture) {
  if (texture.image.empty()) return {};
  if (texture.mips.empty())
    return linear_levels_of(texture.image, mip_chain(texture.image, texture.color), texture.color);
  return linear_levels_of(texture.image, texture.mips, texture.color);
}

}  // namespace relievo
