// STL (binary and ASCII). Read here rather than through OpenMesh: OpenMesh 9's STL reader cannot read
// binary STL from memory and returns an empty mesh as success for truncated or random files. STL is a
// triangle soup, so corners at the same position are welded into one vertex.
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <string_view>
#include <unordered_map>

#include "core/error.h"
#include "mesh/polygon_soup.h"

namespace relievo {

namespace {

// Welds corners with bit-identical coordinates (STL repeats each shared corner once per triangle).
class VertexWelder {
 public:
  explicit VertexWelder(PolygonSoup* soup) : soup_(soup) {}
  int64_t index(const glm::vec3& p) {
    Key key;
    std::memcpy(key.bits, &p, sizeof(key.bits));
    const auto [it, inserted] = indices_.try_emplace(key, int64_t(soup_->positions.size()));
    if (inserted) soup_->positions.push_back(p);
    return it->second;
  }

 private:
  struct Key {
    uint32_t bits[3];
    bool operator==(const Key& other) const { return std::memcmp(bits, other.bits, sizeof(bits)) == 0; }
  };
  struct KeyHash {
    size_t operator()(const Key& k) const {
      return (size_t(k.bits[0]) * 73856093u) ^ (size_t(k.bits[1]) * 19349663u) ^
             (size_t(k.bits[2]) * 83492791u);
    }
  };
  PolygonSoup* soup_;
  std::unordered_map<Key, int64_t, KeyHash> indices_;
};

PolygonSoup read_binary_stl(const std::vector<uint8_t>& bytes, const std::string& file) {
  if (bytes.size() < 84)
    throw InputError(file, "truncated: shorter than the 84-byte header of a binary STL file");
  uint32_t triangle_count = 0;
  std::memcpy(&triangle_count, bytes.data() + 80, 4);  // little-endian on every supported platform
  const uint64_t needed = 84 + uint64_t(triangle_count) * 50;
  if (bytes.size() < needed)
    throw InputError(file, "truncated or not an STL file: the header declares " +
                               std::to_string(triangle_count) + " triangles (" + std::to_string(needed) +
                               " bytes), the file has " + std::to_string(bytes.size()) + " bytes");
  check_limit(triangle_count, kMaxTriangles, "triangles", file);
  PolygonSoup soup;
  VertexWelder welder(&soup);
  soup.face_sizes.reserve(triangle_count);
  for (uint32_t t = 0; t < triangle_count; ++t) {
    const uint8_t* record = bytes.data() + 84 + size_t(t) * 50;
    float values[12];
    std::memcpy(values, record, sizeof(values));  // facet normal, then three corners
    int64_t corner[3];
    for (int k = 0; k < 3; ++k) {
      const glm::vec3 p(values[3 + 3 * k], values[4 + 3 * k], values[5 + 3 * k]);
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
        throw InputError(file,
                         "triangle " + std::to_string(t) + " has a non-finite coordinate (NaN or infinity)");
      corner[k] = welder.index(p);
    }
    soup.add_face({corner[0], corner[1], corner[2]});
  }
  return soup;
}

PolygonSoup read_ascii_stl(const std::vector<uint8_t>& bytes, const std::string& file) {
  const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  PolygonSoup soup;
  VertexWelder welder(&soup);
  std::vector<int64_t> loop;
  size_t position = 0;
  const auto next_token = [&]() {
    while (position < text.size() && std::isspace(static_cast<unsigned char>(text[position]))) ++position;
    const size_t start = position;
    while (position < text.size() && !std::isspace(static_cast<unsigned char>(text[position]))) ++position;
    return text.substr(start, position - start);
  };
  bool ended = false;
  for (std::string_view token = next_token(); !token.empty(); token = next_token()) {
    if (token == "vertex") {
      float c[3];
      for (float& value : c) {
        const std::string_view number = next_token();
        const auto [end, error] = std::from_chars(number.data(), number.data() + number.size(), value);
        if (number.empty()) throw InputError(file, "truncated: the file ends inside a vertex");
        if (error != std::errc() || end != number.data() + number.size())
          throw InputError(file, "vertex coordinate '" + printable_excerpt(number) + "' is not a number");
        if (!std::isfinite(value))
          throw InputError(file, "vertex coordinate '" + printable_excerpt(number) + "' is not finite");
      }
      if (loop.size() == kMaxPolygonCorners)
        throw InputError(file, "a facet has more than " + std::to_string(kMaxPolygonCorners) + " vertices");
      loop.push_back(welder.index({c[0], c[1], c[2]}));
    } else if (token == "endloop") {
      if (loop.size() < 3) throw InputError(file, "a facet has fewer than three vertices");
      soup.corners.insert(soup.corners.end(), loop.begin(), loop.end());
      soup.face_sizes.push_back(uint32_t(loop.size()));
      loop.clear();
    } else if (token == "endsolid") {
      ended = true;
      break;
    }
  }
  if (!ended) throw InputError(file, "truncated: the ASCII STL file has no endsolid line");
  return soup;
}

}  // namespace

PolygonSoup read_stl(const std::vector<uint8_t>& bytes, const std::string& file) {
  // Binary files may also begin with "solid", so the size decides first: a binary STL is exactly
  // 84 + 50 n bytes long.
  if (bytes.size() >= 84) {
    uint32_t triangle_count = 0;
    std::memcpy(&triangle_count, bytes.data() + 80, 4);
    if (bytes.size() == 84 + uint64_t(triangle_count) * 50) return read_binary_stl(bytes, file);
  }
  const bool starts_solid = bytes.size() >= 5 && std::memcmp(bytes.data(), "solid", 5) == 0;
  if (starts_solid && !contains_binary_data(bytes)) return read_ascii_stl(bytes, file);
  return read_binary_stl(bytes, file);
}

}  // namespace relievo
