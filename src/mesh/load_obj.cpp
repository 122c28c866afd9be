// Wavefront OBJ: `v x y z [w | r g b [a]]`, `vn`, `vt`, `f` with v, v/vt, v//vn and v/vt/vn corners
// (negative indices count back from the last one defined), `mtllib` and `usemtl`; other statements
// (groups, objects, smoothing, lines, points) are skipped. Every line is checked as it is read, with its
// number in the messages, and every index must refer to an element defined before it.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <string_view>

#include "core/error.h"
#include "mesh/polygon_soup.h"

namespace relievo {

namespace {

std::vector<std::string_view> split_tokens(std::string_view line) {
  std::vector<std::string_view> tokens;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    const size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    if (i > start) tokens.push_back(line.substr(start, i - start));
  }
  return tokens;
}

class ObjReader {
 public:
  ObjReader(std::string_view text, const std::string& file) : text_(text), file_(file) {}

  PolygonSoup read() {
    size_t line_number = 0;
    for (size_t start = 0; start < text_.size();) {
      size_t end = text_.find('\n', start);
      if (end == std::string_view::npos) end = text_.size();
      std::string_view line = text_.substr(start, end - start);
      start = end + 1;
      ++line_number;
      if (const size_t comment = line.find('#'); comment != std::string_view::npos)
        line = line.substr(0, comment);
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
      const std::vector<std::string_view> tokens = split_tokens(line);
      if (tokens.empty()) continue;
      where_ = "line " + std::to_string(line_number) + ": ";
      statement(tokens);
    }
    if (soup_.face_sizes.empty())
      fail(soup_.positions.empty() ? "no vertices and no faces: not an OBJ model" : "no faces");
    return finish();
  }

 private:
  [[noreturn]] void fail(const std::string& reason) const { throw InputError(file_, reason); }
  [[noreturn]] void fail_here(const std::string& reason) const { fail(where_ + reason); }

  void statement(const std::vector<std::string_view>& tokens) {
    const std::string_view keyword = tokens[0];
    if (keyword == "v") {
      vertex(tokens);
    } else if (keyword == "vn") {
      if (tokens.size() != 4) fail_here("a normal needs three values");
      normals_.push_back(vector3(tokens, "normal"));
    } else if (keyword == "vt") {
      if (tokens.size() < 2 || tokens.size() > 4) fail_here("a texture coordinate needs one to three values");
      texcoords_.emplace_back(value(tokens[1], "texture coordinate"),
                              tokens.size() > 2 ? value(tokens[2], "texture coordinate") : 0.0f);
    } else if (keyword == "f") {
      face(tokens);
    } else if (keyword == "mtllib") {
      for (size_t k = 1; k < tokens.size(); ++k) soup_.material_libraries.emplace_back(tokens[k]);
    } else if (keyword == "usemtl") {
      if (tokens.size() != 2) fail_here("usemtl needs one material name");
      use_material(tokens[1]);
    }
  }

  float value(std::string_view token, const char* what) const {
    float v = 0.0f;
    const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), v);
    if (error != std::errc() || end != token.data() + token.size())
      fail_here(std::string(what) + " value '" + printable_excerpt(token) + "' is not a number");
    if (!std::isfinite(v))
      fail_here(std::string(what) + " value '" + printable_excerpt(token) + "' is not a finite number");
    return v;
  }

  glm::vec3 vector3(const std::vector<std::string_view>& tokens, const char* what) const {
    return {value(tokens[1], what), value(tokens[2], what), value(tokens[3], what)};
  }

  // x y z, x y z w (w is ignored: rational curves are not read), x y z r g b or x y z r g b a.
  void vertex(const std::vector<std::string_view>& tokens) {
    if (tokens.size() < 4) fail_here("a vertex needs three coordinates");
    if (tokens.size() == 6 || tokens.size() > 8)
      fail_here("a vertex has " + std::to_string(tokens.size() - 1) +
                " values; expected x y z, x y z w, or x y z r g b");
    soup_.positions.push_back(vector3(tokens, "vertex"));
    if (tokens.size() == 5) value(tokens[4], "vertex");
    if (tokens.size() >= 7) {
      const glm::vec3 c(value(tokens[4], "vertex"), value(tokens[5], "vertex"), value(tokens[6], "vertex"));
      if (tokens.size() == 8) value(tokens[7], "vertex");            // alpha: colours here are opaque
      colors_.resize(soup_.positions.size() - 1, glm::vec3(-1.0f));  // -1: no colour given
      colors_.push_back(c);
      largest_color_ = std::max({largest_color_, c.r, c.g, c.b});
    }
  }

  // An index of a corner part, 1-based or negative (relative), checked against the `defined` elements.
  size_t index(std::string_view part, size_t defined, const char* what, const char* plural,
               std::string_view corner) const {
    int64_t i = 0;
    const auto [end, error] = std::from_chars(part.data(), part.data() + part.size(), i);
    if (error != std::errc() || end != part.data() + part.size() || i == 0)
      fail_here("bad face corner '" + printable_excerpt(corner) + "'");
    const int64_t absolute = i < 0 ? int64_t(defined) + i + 1 : i;
    if (absolute < 1 || absolute > int64_t(defined))
      fail_here("face refers to " + std::string(what) + " " + std::to_string(i) + ", but only " +
                std::to_string(defined) + " " + plural + " are defined before it");
    return size_t(absolute - 1);
  }

  void face(const std::vector<std::string_view>& tokens) {
    if (tokens.size() < 4) fail_here("a face needs at least three corners");
    if (tokens.size() - 1 > kMaxPolygonCorners)
      fail_here("a face has " + std::to_string(tokens.size() - 1) + " corners, more than the limit of " +
                std::to_string(kMaxPolygonCorners));
    check_limit(soup_.corners.size() + tokens.size(), uint64_t(kMaxTriangles) * 3, "face corners", file_);
    for (size_t k = 1; k < tokens.size(); ++k) {
      const std::string_view corner = tokens[k];
      // v, v/vt, v//vn or v/vt/vn: the vertex is required, and a part after a slash may be empty only
      // when it is the texture coordinate followed by a normal.
      std::string_view parts[3];
      size_t part_count = 0, start = 0;
      for (;;) {
        const size_t slash = corner.find('/', start);
        if (part_count == 3) fail_here("bad face corner '" + printable_excerpt(corner) + "'");
        parts[part_count++] = corner.substr(start, slash == std::string_view::npos ? slash : slash - start);
        if (slash == std::string_view::npos) break;
        start = slash + 1;
      }
      if (part_count == 2 && parts[1].empty())
        fail_here("bad face corner '" + printable_excerpt(corner) + "'");
      const size_t v = index(parts[0], soup_.positions.size(), "vertex", "vertices", corner);
      soup_.corners.push_back(int64_t(v));
      if (part_count >= 2 && !parts[1].empty()) {
        const size_t t =
            index(parts[1], texcoords_.size(), "texture coordinate", "texture coordinates", corner);
        soup_.corner_texcoords.resize(soup_.corners.size() - 1, glm::vec2(0.0f));
        soup_.corner_texcoords.push_back(texcoords_[t]);
      }
      if (part_count == 3) {
        const size_t n = index(parts[2], normals_.size(), "normal", "normals", corner);
        corner_normals_.resize(soup_.positions.size(), kNoNormal);
        corner_normals_[v] = n;  // a vertex takes the normal of its last corner
      }
    }
    soup_.face_sizes.push_back(uint32_t(tokens.size() - 1));
    if (!soup_.material_names.empty()) soup_.face_materials.push_back(current_material_);
  }

  void use_material(std::string_view name) {
    const auto it = std::find(soup_.material_names.begin(), soup_.material_names.end(), name);
    if (soup_.material_names.empty()) soup_.face_materials.assign(soup_.face_sizes.size(), UINT32_MAX);
    current_material_ = uint32_t(it - soup_.material_names.begin());
    if (it == soup_.material_names.end()) soup_.material_names.emplace_back(name);
  }

  // Per-vertex data is kept only when every vertex has it (else normals are computed and colours are
  // absent); colours written as 0..255 are divided by 255.
  PolygonSoup finish() {
    const size_t count = soup_.positions.size();
    if (!soup_.corner_texcoords.empty()) soup_.corner_texcoords.resize(soup_.corners.size(), glm::vec2(0.0f));
    corner_normals_.resize(count, kNoNormal);
    if (std::find(corner_normals_.begin(), corner_normals_.end(), kNoNormal) == corner_normals_.end())
      for (size_t n : corner_normals_) soup_.normals.push_back(normals_[n]);
    if (!colors_.empty()) {
      colors_.resize(count, glm::vec3(-1.0f));
      const float scale = largest_color_ > 1.0f ? 1.0f / 255.0f : 1.0f;
      for (const glm::vec3& c : colors_)
        soup_.colors.push_back(c.r < 0.0f ? glm::vec4(0.5f, 0.5f, 0.5f, 1.0f) : glm::vec4(c * scale, 1.0f));
    }
    return std::move(soup_);
  }

  static constexpr size_t kNoNormal = SIZE_MAX;
  std::string_view text_;
  const std::string& file_;
  std::string where_;
  PolygonSoup soup_;
  std::vector<glm::vec3> normals_;
  std::vector<glm::vec2> texcoords_;
  std::vector<glm::vec3> colors_;       // -1: the vertex had no colour
  std::vector<size_t> corner_normals_;  // per vertex: the normal of its last corner, or kNoNormal
  float largest_color_ = 0.0f;
  uint32_t current_material_ = UINT32_MAX;
};

}  // namespace

PolygonSoup read_obj(const std::vector<uint8_t>& bytes, const std::string& file) {
  if (contains_binary_data(bytes)) throw InputError(file, "binary data, not a text OBJ file");
  return ObjReader(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()), file).read();
}

}  // namespace relievo
