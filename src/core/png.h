// PNG writing (8-bit grey/RGB/RGBA and 16-bit grey) and reading, always through write_file_atomic.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <filesystem>

#include "core/image.h"

namespace relievo {

using Rgb8 = glm::u8vec3;
using Rgba8 = glm::u8vec4;

void write_png(const std::filesystem::path& path, const Image<uint8_t>& grey);
void write_png(const std::filesystem::path& path, const Image<Rgb8>& rgb);
void write_png(const std::filesystem::path& path, const Image<Rgba8>& rgba);
/// 16-bit greyscale PNG (e.g. height maps); values are written big-endian as PNG requires.
void write_png16(const std::filesystem::path& path, const Image<uint16_t>& grey);

/// Encodes to PNG bytes in memory (for embedding in glTF, or to encode while other work runs).
std::vector<uint8_t> encode_png(const Image<uint8_t>& grey);
std::vector<uint8_t> encode_png(const Image<Rgb8>& rgb);
std::vector<uint8_t> encode_png(const Image<Rgba8>& rgba);
std::vector<uint8_t> encode_png16(const Image<uint16_t>& grey);

/// Reads a PNG as 8-bit RGBA / 16-bit grey. Throws InputError.
Image<Rgba8> read_png_rgba(const std::filesystem::path& path);
Image<uint16_t> read_png16(const std::filesystem::path& path);

/// Converts a float in [0, 1] (clamped; NaN gives 0) to 8 bits with rounding.
uint8_t to_unorm8(float value);
Rgb8 to_rgb8(glm::vec3 value);

}  // namespace relievo
