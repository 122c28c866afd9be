// PLY (ASCII, binary little- and big-endian). Read here rather than through OpenMesh: OpenMesh 9's PLY
// reader aborts the process on a header-only or truncated binary file and reads garbage from a truncated
// ASCII one. Every read below is bounds-checked, and declared counts are checked against the bytes left
// before anything is allocated.
#include <algorithm>
#include <bit>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <optional>
#include <string_view>

#include "core/error.h"
#include "mesh/polygon_soup.h"

namespace relievo {

namespace {

enum class PlyType { int8, uint8, int16, uint16, int32, uint32, float32, float64 };
enum class PlyFormat { ascii, binary_little_endian, binary_big_endian };

struct PlyProperty {
  std::string name;
  PlyType type = PlyType::float32;
  bool is_list = false;
  PlyType count_type = PlyType::uint8;
};

struct PlyElement {
  std::string name;
  size_t count = 0;
  std::vector<PlyProperty> properties;
};

struct PlyHeader {
  PlyFormat format = PlyFormat::ascii;
  std::vector<PlyElement> elements;
  size_t body_start = 0;
  std::vector<std::string> texture_files;  // `comment TextureFile NAME` (MeshLab's convention)
};

size_t type_size(PlyType type) {
  switch (type) {
    case PlyType::int8:
    case PlyType::uint8:
      return 1;
    case PlyType::int16:
    case PlyType::uint16:
      return 2;
    case PlyType::int32:
    case PlyType::uint32:
    case PlyType::float32:
      return 4;
    case PlyType::float64:
      return 8;
  }
  return 0;
}

std::optional<PlyType> parse_type(std::string_view name) {
  if (name == "char" || name == "int8") return PlyType::int8;
  if (name == "uchar" || name == "uint8") return PlyType::uint8;
  if (name == "short" || name == "int16") return PlyType::int16;
  if (name == "ushort" || name == "uint16") return PlyType::uint16;
  if (name == "int" || name == "int32") return PlyType::int32;
  if (name == "uint" || name == "uint32") return PlyType::uint32;
  if (name == "float" || name == "float32") return PlyType::float32;
  if (name == "double" || name == "float64") return PlyType::float64;
  return std::nullopt;
}

std::vector<std::string_view> words(std::string_view line) {
  std::vector<std::string_view> out;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    const size_t start = i;
    while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
  return out;
}

PlyHeader parse_header(std::string_view text, const std::string& file) {
  if (text.substr(0, 4) != "ply\n" && text.substr(0, 5) != "ply\r\n")
    throw InputError(file, "not a PLY file (it does not start with 'ply')");
  PlyHeader header;
  bool format_seen = false;
  size_t position = text.find('\n') + 1;
  for (int line_number = 2;; ++line_number) {
    const size_t end = text.find('\n', position);
    if (end == std::string_view::npos) throw InputError(file, "truncated PLY header (no end_header line)");
    const std::string_view line = text.substr(position, end - position);
    const std::vector<std::string_view> w = words(line);
    position = end + 1;
    const std::string where = "PLY header line " + std::to_string(line_number) + ": ";
    if (w.size() >= 3 && w[0] == "comment" && w[1] == "TextureFile") {
      // The name is the rest of the line, spaces included.
      std::string name(line.substr(line.find("TextureFile") + std::string_view("TextureFile").size()));
      while (!name.empty() && (name.front() == ' ' || name.front() == '\t')) name.erase(name.begin());
      while (!name.empty() && (name.back() == ' ' || name.back() == '\r' || name.back() == '\t')) name.pop_back();
      header.texture_files.push_back(name);
      continue;
    }
    if (w.empty() || w[0] == "comment" || w[0] == "obj_info") continue;
    if (w[0] == "end_header") break;
    if (w[0] == "format") {
      if (w.size() != 3 || w[2] != "1.0") throw InputError(file, where + "expected 'format <type> 1.0'");
      if (w[1] == "ascii")
        header.format = PlyFormat::ascii;
      else if (w[1] == "binary_little_endian")
        header.format = PlyFormat::binary_little_endian;
      else if (w[1] == "binary_big_endian")
        header.format = PlyFormat::binary_big_endian;
      else
        throw InputError(file, where + "unknown format '" + printable_excerpt(w[1]) + "'");
      format_seen = true;
    } else if (w[0] == "element") {
      size_t count = 0;
      if (w.size() != 3 || std::from_chars(w[2].data(), w[2].data() + w[2].size(), count).ec != std::errc())
        throw InputError(file, where + "expected 'element <name> <count>'");
      header.elements.push_back({std::string(w[1]), count, {}});
    } else if (w[0] == "property") {
      if (header.elements.empty()) throw InputError(file, where + "property before any element");
      PlyProperty property;
      if (w.size() == 5 && w[1] == "list") {
        const auto count_type = parse_type(w[2]), item_type = parse_type(w[3]);
        if (!count_type || !item_type) throw InputError(file, where + "unknown property type");
        property = {std::string(w[4]), *item_type, true, *count_type};
      } else if (w.size() == 3) {
        const auto type = parse_type(w[1]);
        if (!type) throw InputError(file, where + "unknown property type '" + printable_excerpt(w[1]) + "'");
        property = {std::string(w[2]), *type, false, PlyType::uint8};
      } else {
        throw InputError(file, where + "malformed property line");
      }
      header.elements.back().properties.push_back(property);
    } else {
      throw InputError(file, where + "unknown keyword '" + printable_excerpt(w[0]) + "'");
    }
  }
  if (!format_seen) throw InputError(file, "PLY header has no format line");
  header.body_start = position;
  return header;
}

// Reads the values of the body, ASCII tokens or binary numbers, with bounds checks.
class PlyBody {
 public:
  PlyBody(std::string_view body, PlyFormat format, const std::string& file)
      : body_(body), format_(format), file_(file) {}

  size_t remaining() const { return body_.size() - position_; }

  double read(PlyType type, const std::string& context) {
    if (format_ == PlyFormat::ascii) return read_token(context);
    const size_t size = type_size(type);
    if (remaining() < size) throw InputError(file_, "truncated: the data ends inside " + context);
    unsigned char raw[8];
    std::memcpy(raw, body_.data() + position_, size);
    position_ += size;
    const bool file_little = format_ == PlyFormat::binary_little_endian;
    if (file_little != (std::endian::native == std::endian::little)) std::reverse(raw, raw + size);
    switch (type) {
      case PlyType::int8:
        return double(static_cast<int8_t>(raw[0]));
      case PlyType::uint8:
        return double(raw[0]);
      case PlyType::int16:
        return double(load<int16_t>(raw));
      case PlyType::uint16:
        return double(load<uint16_t>(raw));
      case PlyType::int32:
        return double(load<int32_t>(raw));
      case PlyType::uint32:
        return double(load<uint32_t>(raw));
      case PlyType::float32:
        return double(load<float>(raw));
      case PlyType::float64:
        return load<double>(raw);
    }
    return 0.0;
  }

 private:
  template <class T>
  static T load(const unsigned char* raw) {
    T value;
    std::memcpy(&value, raw, sizeof(T));
    return value;
  }

  double read_token(const std::string& context) {
    while (position_ < body_.size() && std::isspace(static_cast<unsigned char>(body_[position_])))
      ++position_;
    const size_t start = position_;
    while (position_ < body_.size() && !std::isspace(static_cast<unsigned char>(body_[position_])))
      ++position_;
    if (position_ == start) throw InputError(file_, "truncated: the data ends inside " + context);
    const std::string_view token = body_.substr(start, position_ - start);
    double value = 0.0;
    const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (error != std::errc() || end != token.data() + token.size())
      throw InputError(file_, "'" + printable_excerpt(token) + "' in " + context + " is not a number");
    return value;
  }

  std::string_view body_;
  PlyFormat format_;
  const std::string& file_;
  size_t position_ = 0;
};

// Smallest size a row of the element can take: bytes (binary) or characters (ASCII, "0 " per value).
size_t minimum_row_size(const PlyElement& element, PlyFormat format) {
  size_t size = 0;
  for (const PlyProperty& property : element.properties)
    size +=
        format == PlyFormat::ascii ? 2 : type_size(property.is_list ? property.count_type : property.type);
  return size;
}

float color_scale(PlyType type) {
  switch (type) {
    case PlyType::uint8:
      return 1.0f / 255.0f;
    case PlyType::int8:
      return 1.0f / 127.0f;
    case PlyType::uint16:
      return 1.0f / 65535.0f;
    case PlyType::int16:
      return 1.0f / 32767.0f;
    default:
      return 1.0f;  // floating point colours are already in [0, 1]; 32-bit integers are not used
  }
}

int property_index(const PlyElement& element, std::initializer_list<std::string_view> names) {
  for (size_t i = 0; i < element.properties.size(); ++i)
    for (std::string_view name : names)
      if (element.properties[i].name == name && !element.properties[i].is_list) return int(i);
  return -1;
}

// A row takes at least one byte even when the element has no properties: a count is never trusted
// beyond the bytes that follow (an empty element of 10^18 rows would otherwise be looped over).
void check_element_fits(const PlyElement& element, PlyFormat format, size_t remaining, const std::string& file) {
  const size_t minimum = std::max<size_t>(1, minimum_row_size(element, format));
  if (element.count > remaining / minimum + 1)
    throw InputError(file, "truncated: the header declares " + std::to_string(element.count) + " " +
                               printable_excerpt(element.name) + " elements, but only " +
                               std::to_string(remaining) + " bytes of data follow");
}

// Per-vertex coordinates become per-corner ones (as the file stores them: bottom-left origin).
void spread_vertex_texcoords(const std::vector<glm::vec2>& vertex_texcoords, PolygonSoup* soup) {
  if (vertex_texcoords.empty() || vertex_texcoords.size() != soup->positions.size()) return;
  soup->corner_texcoords.reserve(soup->corners.size());
  for (int64_t c : soup->corners)
    soup->corner_texcoords.push_back(c >= 0 && uint64_t(c) < vertex_texcoords.size() ? vertex_texcoords[size_t(c)]
                                                                                   : glm::vec2(0.0f));
}

}  // namespace

PolygonSoup read_ply(const std::vector<uint8_t>& bytes, const std::string& file) {
  const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  const PlyHeader header = parse_header(text, file);
  PlyBody body(text.substr(header.body_start), header.format, file);
  PolygonSoup soup;
  bool vertices_seen = false, faces_seen = false;
  std::vector<glm::vec2> vertex_texcoords;
  std::vector<double> row;
  for (const PlyElement& element : header.elements) {
    check_element_fits(element, header.format, body.remaining(), file);
    const bool is_vertex = element.name == "vertex", is_face = element.name == "face";
    const int x = property_index(element, {"x"}), y = property_index(element, {"y"}),
              z = property_index(element, {"z"});
    const int nx = property_index(element, {"nx"}), ny = property_index(element, {"ny"}),
              nz = property_index(element, {"nz"});
    const int color[4] = {property_index(element, {"red", "r", "diffuse_red"}),
                          property_index(element, {"green", "g", "diffuse_green"}),
                          property_index(element, {"blue", "b", "diffuse_blue"}),
                          property_index(element, {"alpha", "a", "diffuse_alpha"})};
    if (is_vertex) {
      if (x < 0 || y < 0 || z < 0) throw InputError(file, "the vertex element has no x, y and z properties");
      vertices_seen = true;
      check_limit(soup.positions.size() + uint64_t(element.count), kMaxVertices, "vertices", file);
      soup.positions.reserve(soup.positions.size() + element.count);
    }
    const bool has_normals = is_vertex && nx >= 0 && ny >= 0 && nz >= 0;
    const bool has_colors = is_vertex && color[0] >= 0 && color[1] >= 0 && color[2] >= 0;
    const int tex_u = property_index(element, {"s", "texture_u", "u"}), tex_v = property_index(element, {"t", "texture_v", "v"});
    const bool has_texcoords = is_vertex && tex_u >= 0 && tex_v >= 0;
    int face_list = -1;
    const int face_object = is_face ? property_index(element, {"object"}) : -1;  // written by save_mesh
    if (is_face) {
      for (size_t i = 0; i < element.properties.size(); ++i)
        if (element.properties[i].is_list &&
            (element.properties[i].name == "vertex_indices" || element.properties[i].name == "vertex_index"))
          face_list = int(i);
      if (face_list < 0) throw InputError(file, "the face element has no vertex_indices list");
      faces_seen = true;
      check_limit(soup.face_sizes.size() + uint64_t(element.count), kMaxTriangles, "faces", file);
      soup.face_sizes.reserve(soup.face_sizes.size() + element.count);
      // Object indices stay parallel to the faces when only some face elements carry them.
      if (face_object >= 0) soup.face_objects.resize(soup.face_sizes.size(), 0);
    }
    row.resize(element.properties.size());
    for (size_t item = 0; item < element.count; ++item) {
      const std::string context = element.name + " " + std::to_string(item);
      for (size_t p = 0; p < element.properties.size(); ++p) {
        const PlyProperty& property = element.properties[p];
        if (!property.is_list) {
          row[p] = body.read(property.type, context);
          continue;
        }
        const double length = body.read(property.count_type, context);
        if (!(length >= 0.0) || length != std::floor(length) || length > double(body.remaining()))
          throw InputError(file, "bad list length in " + context);
        for (size_t k = 0; k < size_t(length); ++k) {
          const double value = body.read(property.type, context);
          if (int(p) != face_list) continue;
          // Checked before the conversion: a float-typed index of inf, NaN or 1e300 has no integer value.
          if (!(std::abs(value) <= 9007199254740992.0))
            throw InputError(file, context + " has a vertex index out of range");
          if (value != std::floor(value)) throw InputError(file, context + " has a non-integer vertex index");
          soup.corners.push_back(int64_t(value));
        }
        if (int(p) == face_list) soup.face_sizes.push_back(uint32_t(length));
      }
      if (face_object >= 0) {
        const double object = row[size_t(face_object)];
        if (!(object >= 0.0) || object > 1e6) throw InputError(file, context + " has a bad object index");
        soup.face_objects.push_back(uint32_t(object));
      }
      if (!is_vertex) continue;
      soup.positions.emplace_back(float(row[size_t(x)]), float(row[size_t(y)]), float(row[size_t(z)]));
      if (has_normals)
        soup.normals.emplace_back(float(row[size_t(nx)]), float(row[size_t(ny)]), float(row[size_t(nz)]));
      if (has_colors) {
        glm::vec4 c(1.0f);
        for (int k = 0; k < 4; ++k)
          if (color[k] >= 0)
            c[k] = float(row[size_t(color[k])]) * color_scale(element.properties[size_t(color[k])].type);
        soup.colors.push_back(c);
      }
      if (has_texcoords) vertex_texcoords.emplace_back(float(row[size_t(tex_u)]), float(row[size_t(tex_v)]));
    }
    if (is_face && !soup.face_objects.empty()) soup.face_objects.resize(soup.face_sizes.size(), 0);
  }
  if (!vertices_seen) throw InputError(file, "the PLY file has no vertex element");
  if (!faces_seen) throw InputError(file, "no faces (the PLY file has no face element)");
  spread_vertex_texcoords(vertex_texcoords, &soup);
  soup.texture_files = header.texture_files;
  return soup;
}

}  // namespace relievo
