#include "core/png.h"

#include <stb_image.h>
#include <stb_image_write.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <cstring>

#include "core/error.h"
#include "core/file_io.h"

// Exported by libstb (stb_image_write's deflate); not declared in its public header without the
// implementation macro.
extern "C" unsigned char* stbi_zlib_compress(unsigned char* data, int data_len, int* out_len, int quality);

namespace relievo {

namespace {

void append_bytes(std::vector<uint8_t>* out, void* data, int size) {
  const auto* bytes = static_cast<const uint8_t*>(data);
  out->insert(out->end(), bytes, bytes + size);
}

// Deflate level 5 with the Paeth filter on every row instead of stb's defaults (level 8, the best of five
// filters tried per row): the renders are smooth, so Paeth predicts them well and the extra search buys
// little (tools/bench/README.md has the figures). stb's settings are globals: set once, before the first
// encode, and never changed.
void configure_stb_writer() {
  static const bool configured = [] {
    stbi_write_png_compression_level = 5;
    stbi_write_force_png_filter = 4;  // Paeth
    return true;
  }();
  (void)configured;
}

std::vector<uint8_t> encode_8bit(const void* pixels, int width, int height, int channels) {
  if (width <= 0 || height <= 0) throw IoError("PNG", "cannot encode an empty image");
  configure_stb_writer();
  std::vector<uint8_t> out;
  const int ok = stbi_write_png_to_func(
      [](void* context, void* data, int size) { append_bytes(static_cast<std::vector<uint8_t>*>(context), data, size); },
      &out, width, height, channels, pixels, width * channels);
  if (!ok) throw IoError("PNG", "encoding failed");
  return out;
}

uint32_t crc32(const uint8_t* data, size_t size, uint32_t crc = 0) {
  static const std::array<uint32_t, 256> table = [] {
    std::array<uint32_t, 256> t{};
    for (uint32_t n = 0; n < 256; ++n) {
      uint32_t c = n;
      for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xedb88320u ^ (c >> 1) : c >> 1;
      t[n] = c;
    }
    return t;
  }();
  crc = ~crc;
  for (size_t i = 0; i < size; ++i) crc = table[(crc ^ data[i]) & 0xffu] ^ (crc >> 8);
  return ~crc;
}

void put_u32(std::vector<uint8_t>* out, uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out->push_back(uint8_t(v >> shift));
}

void put_chunk(std::vector<uint8_t>* out, const char type[4], const std::vector<uint8_t>& data) {
  put_u32(out, uint32_t(data.size()));
  const size_t start = out->size();
  out->insert(out->end(), type, type + 4);
  out->insert(out->end(), data.begin(), data.end());
  put_u32(out, crc32(out->data() + start, out->size() - start));
}

}  // namespace

uint8_t to_unorm8(float value) {
  if (!(value > 0.0f)) return 0;
  if (value >= 1.0f) return 255;
  return uint8_t(std::lround(value * 255.0f));
}

Rgb8 to_rgb8(glm::vec3 value) { return {to_unorm8(value.r), to_unorm8(value.g), to_unorm8(value.b)}; }

std::vector<uint8_t> encode_png(const Image<uint8_t>& grey) {
  return encode_8bit(grey.pixels.data(), grey.width, grey.height, 1);
}
std::vector<uint8_t> encode_png(const Image<Rgb8>& rgb) { return encode_8bit(rgb.pixels.data(), rgb.width, rgb.height, 3); }
std::vector<uint8_t> encode_png(const Image<Rgba8>& rgba) {
  return encode_8bit(rgba.pixels.data(), rgba.width, rgba.height, 4);
}

std::vector<uint8_t> encode_png16(const Image<uint16_t>& grey) {
  if (grey.empty()) throw IoError("PNG", "cannot encode an empty image");
  // Raw scanlines, each prefixed by filter type 0, samples big-endian.
  const size_t row_bytes = 1 + size_t(grey.width) * 2;
  std::vector<uint8_t> raw(row_bytes * size_t(grey.height));
  for (int y = 0; y < grey.height; ++y) {
    uint8_t* row = raw.data() + size_t(y) * row_bytes;
    row[0] = 0;
    for (int x = 0; x < grey.width; ++x) {
      const uint16_t v = grey(x, y);
      row[1 + 2 * x] = uint8_t(v >> 8);
      row[2 + 2 * x] = uint8_t(v & 0xffu);
    }
  }
  int compressed_size = 0;
  unsigned char* compressed = stbi_zlib_compress(raw.data(), int(raw.size()), &compressed_size, 6);
  if (!compressed) throw IoError("PNG", "compression failed");
  std::vector<uint8_t> idat(compressed, compressed + compressed_size);
  std::free(compressed);

  std::vector<uint8_t> out = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  std::vector<uint8_t> header;
  put_u32(&header, uint32_t(grey.width));
  put_u32(&header, uint32_t(grey.height));
  header.insert(header.end(), {16, 0, 0, 0, 0});  // bit depth 16, greyscale, deflate, no filter, no interlace
  put_chunk(&out, "IHDR", header);
  put_chunk(&out, "IDAT", idat);
  put_chunk(&out, "IEND", {});
  return out;
}

void write_png(const std::filesystem::path& path, const Image<uint8_t>& grey) {
  write_file_atomic(path, encode_8bit(grey.pixels.data(), grey.width, grey.height, 1));
}
void write_png(const std::filesystem::path& path, const Image<Rgb8>& rgb) { write_file_atomic(path, encode_png(rgb)); }
void write_png(const std::filesystem::path& path, const Image<Rgba8>& rgba) { write_file_atomic(path, encode_png(rgba)); }
void write_png16(const std::filesystem::path& path, const Image<uint16_t>& grey) {
  write_file_atomic(path, encode_png16(grey));
}

Image<Rgba8> read_png_rgba(const std::filesystem::path& path) {
  const std::vector<uint8_t> bytes = read_file(path);
  int w = 0, h = 0, n = 0;
  stbi_uc* data = stbi_load_from_memory(bytes.data(), int(bytes.size()), &w, &h, &n, 4);
  if (!data) throw InputError(path.string(), std::string("not a readable image: ") + stbi_failure_reason());
  Image<Rgba8> image(w, h);
  std::memcpy(image.pixels.data(), data, size_t(w) * size_t(h) * 4);
  stbi_image_free(data);
  return image;
}

Image<uint16_t> read_png16(const std::filesystem::path& path) {
  const std::vector<uint8_t> bytes = read_file(path);
  int w = 0, h = 0, n = 0;
  stbi_us* data = stbi_load_16_from_memory(bytes.data(), int(bytes.size()), &w, &h, &n, 1);
  if (!data) throw InputError(path.string(), std::string("not a readable image: ") + stbi_failure_reason());
  Image<uint16_t> image(w, h);
  std::memcpy(image.pixels.data(), data, size_t(w) * size_t(h) * 2);
  stbi_image_free(data);
  return image;
}

}  // namespace relievo
