// Writing small mesh files in code for the mesh tests.
#pragma once

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/rng.h"

namespace relievo::test {

inline std::filesystem::path write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

inline std::filesystem::path write_bytes(const std::filesystem::path& path,
                                         const std::vector<uint8_t>& bytes) {
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
  return path;
}

/// Deterministic noise, as a file of "random bytes" would be.
inline std::vector<uint8_t> random_bytes(size_t count, uint64_t seed) {
  Rng rng(seed);
  std::vector<uint8_t> bytes(count);
  for (uint8_t& b : bytes) b = uint8_t(rng.next() & 0xffu);
  return bytes;
}

template <class T>
void append_le(std::vector<uint8_t>* bytes, T value) {
  uint8_t raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));
  bytes->insert(bytes->end(), raw, raw + sizeof(T));
}

/// A binary little-endian PLY of a unit square (two triangles) with uchar colours (1, 128/255, 0).
/// @param first_z  z of the first corner (NaN / infinity for bad-input tests)
/// @param last_index  the last index of the second face (out of range for bad-input tests)
inline std::vector<uint8_t> square_binary_ply(float first_z = 0.0f, int32_t last_index = 3) {
  const std::string header =
      "ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
      "property float z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n"
      "element face 2\nproperty list uchar int vertex_indices\nend_header\n";
  std::vector<uint8_t> bytes(header.begin(), header.end());
  const float corners[4][3] = {{0, 0, first_z}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  for (const auto& c : corners) {
    for (float v : c) append_le(&bytes, v);
    bytes.insert(bytes.end(), {255, 128, 0});
  }
  bytes.push_back(3);
  for (int32_t i : {0, 1, 2}) append_le(&bytes, i);
  bytes.push_back(3);
  for (int32_t i : {0, 2, last_index}) append_le(&bytes, i);
  return bytes;
}

}  // namespace relievo::test
