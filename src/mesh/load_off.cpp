// OFF, COFF, NOFF, CNOFF (Geomview's ASCII Object File Format). Read here rather than through OpenMesh:
// OpenMesh 9's OFF reader aborts the process when a header declares more vertices than memory holds,
// reads truncated files without complaint and ignores COFF colours when reading from memory.
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <string_view>

#include "core/error.h"
#include "mesh/polygon_soup.h"

namespace relievo {

namespace {

// Splits the text into lines of whitespace-separated tokens, dropping comments and blank lines.
class OffLines {
 public:
  explicit OffLines(std::string_view text) : text_(text) {}

  /// The next non-empty line's tokens; empty at the end of the file.
  std::vector<std::string_view> next() {
    std::vector<std::string_view> tokens;
    while (tokens.empty() && position_ < text_.size()) {
      size_t end = text_.find('\n', position_);
      if (end == std::string_view::npos) end = text_.size();
      std::string_view line = text_.substr(position_, end - position_);
      position_ = end + 1;
      ++line_number_;
      if (const size_t comment = line.find('#'); comment != std::string_view::npos)
        line = line.substr(0, comment);
      size_t i = 0;
      while (i < line.size()) {
        while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
        const size_t start = i;
        while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
        if (i > start) tokens.push_back(line.substr(start, i - start));
      }
    }
    return tokens;
  }
  size_t line_number() const { return line_number_; }
  size_t remaining() const { return position_ < text_.size() ? text_.size() - position_ : 0; }

 private:
  std::string_view text_;
  size_t position_ = 0;
  size_t line_number_ = 0;
};

template <class T>
T number(std::string_view token, const std::string& file, const std::string& where) {
  T value{};
  const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (error != std::errc() || end != token.data() + token.size())
    throw InputError(file, where + "'" + printable_excerpt(token) + "' is not a number");
  return value;
}

}  // namespace

PolygonSoup read_off(const std::vector<uint8_t>& bytes, const std::string& file) {
  if (contains_binary_data(bytes)) throw InputError(file, "binary data, not a text OFF file");
  OffLines lines(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
  std::vector<std::string_view> tokens = lines.next();
  // The keyword: [ST][C][N]OFF; the counts may follow on the same line.
  std::string_view keyword = tokens.empty() ? std::string_view() : tokens[0];
  const bool has_texcoords = keyword.starts_with("ST");
  if (has_texcoords) keyword.remove_prefix(2);
  const bool has_colors = keyword.starts_with("C");
  if (has_colors) keyword.remove_prefix(1);
  const bool has_normals = keyword.starts_with("N");
  if (has_normals) keyword.remove_prefix(1);
  if (keyword != "OFF")
    throw InputError(file, "not an OFF file (it does not start with OFF, COFF, NOFF or CNOFF)");
  if (tokens.size() > 1 && tokens[1] == "BINARY") throw InputError(file, "binary OFF is not supported");
  tokens.erase(tokens.begin());
  if (tokens.empty()) tokens = lines.next();
  if (tokens.size() < 2) throw InputError(file, "OFF header: expected the vertex and face counts");
  const size_t vertex_count = number<size_t>(tokens[0], file, "OFF header: ");
  const size_t face_count = number<size_t>(tokens[1], file, "OFF header: ");
  // Each vertex line takes at least six characters ("0 0 0\n"), each face line eight ("3 0 1 2\n").
  if (vertex_count > lines.remaining() / 6 + 1 || face_count > lines.remaining() / 8 + 1)
    throw InputError(file, "truncated: the header declares " + std::to_string(vertex_count) +
                               " vertices and " + std::to_string(face_count) +
                               " faces, more than the file can hold");
  check_limit(vertex_count, kMaxVertices, "vertices", file);
  check_limit(face_count, kMaxTriangles, "faces", file);

  PolygonSoup soup;
  soup.positions.reserve(vertex_count);
  const size_t geometry_values = 3 + (has_normals ? 3 : 0);
  for (size_t v = 0; v < vertex_count; ++v) {
    tokens = lines.next();
    const std::string where = "line " + std::to_string(lines.line_number()) + ": ";
    if (tokens.empty())
      throw InputError(file, "truncated: " + std::to_string(vertex_count) + " vertices declared, " +
                                 std::to_string(v) + " found");
    const size_t color_values =
        tokens.size() - std::min(tokens.size(), geometry_values + (has_texcoords ? 2 : 0));
    if (tokens.size() < geometry_values || (has_colors && color_values != 3 && color_values != 4))
      throw InputError(file, where + "wrong number of values for a vertex");
    float values[12] = {};
    for (size_t k = 0; k < std::min<size_t>(tokens.size(), 12); ++k)
      values[k] = number<float>(tokens[k], file, where);
    soup.positions.emplace_back(values[0], values[1], values[2]);
    if (has_normals) soup.normals.emplace_back(values[3], values[4], values[5]);
    if (has_colors) {
      glm::vec4 c(1.0f);
      for (size_t k = 0; k < color_values; ++k) c[int(k)] = values[geometry_values + k];
      soup.colors.push_back(c);
    }
  }
  // Colours are floats in [0, 1] or integers 0..255 (all of them, by the format's rule); a colour of three
  // values is opaque.
  bool integer_colors = false;
  for (const glm::vec4& c : soup.colors)
    integer_colors = integer_colors || glm::any(glm::greaterThan(c, glm::vec4(1.0f)));
  if (integer_colors)
    for (glm::vec4& c : soup.colors) c = glm::vec4(glm::vec3(c) / 255.0f, c.a > 1.0f ? c.a / 255.0f : c.a);

  soup.face_sizes.reserve(face_count);
  for (size_t f = 0; f < face_count; ++f) {
    tokens = lines.next();
    const std::string where = "line " + std::to_string(lines.line_number()) + ": ";
    if (tokens.empty())
      throw InputError(file, "truncated: " + std::to_string(face_count) + " faces declared, " +
                                 std::to_string(f) + " found");
    const size_t size = number<size_t>(tokens[0], file, where);
    // Compared without `size + 1`, which wraps for a declared size of 2^64 - 1.
    if (size > tokens.size() - 1)
      throw InputError(file, where + "the face declares " + printable_excerpt(tokens[0]) +
                                 " corners but lists only " + std::to_string(tokens.size() - 1) + " values");
    for (size_t k = 1; k <= size; ++k) soup.corners.push_back(number<int64_t>(tokens[k], file, where));
    soup.face_sizes.push_back(uint32_t(size));  // trailing values are a face colour, not used
  }
  if (face_count == 0) throw InputError(file, "no faces");
  return soup;
}

}  // namespace relievo
