// OBJ through OpenMesh. OpenMesh's OBJ reader is lenient: it skips vertex lines it cannot parse (which
// silently shifts every later index), ignores unparsable faces and drops out-of-range ones with a message
// on its own error stream. So the bytes are first checked line by line here, with line numbers in the
// messages, and OpenMesh then reads input known to be well formed.
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <mutex>
#include <sstream>
#include <string_view>

#include "core/error.h"
#include "mesh/polygon_soup.h"

namespace relievo {

namespace {

// Float colours, so OBJ colours keep their precision (the default traits store 8 bits per channel).
struct ObjTraits : OpenMesh::DefaultTraits {
  typedef OpenMesh::Vec4f Color;
};
using ObjMesh = OpenMesh::PolyMesh_ArrayKernelT<ObjTraits>;

// Routes OpenMesh's log and error streams away from the terminal while a file is read, so a command prints
// exactly one line of its own; the captured text explains a failed read.
class CapturedOpenMeshMessages {
 public:
  CapturedOpenMeshMessages()
      : lock_(mutex()),
        cerr_was_connected_(omerr().disconnect(std::cerr)),
        log_enabled_(omlog().is_enabled()),
        out_enabled_(omout().is_enabled()) {
    omerr().connect(captured_);
    omlog().disable();
    omout().disable();
  }
  ~CapturedOpenMeshMessages() {
    omerr().flush();
    omerr().disconnect(captured_);
    if (cerr_was_connected_) omerr().connect(std::cerr);
    if (log_enabled_) omlog().enable();
    if (out_enabled_) omout().enable();
  }
  CapturedOpenMeshMessages(const CapturedOpenMeshMessages&) = delete;
  CapturedOpenMeshMessages& operator=(const CapturedOpenMeshMessages&) = delete;

  std::string first_line() {
    omerr().flush();
    const std::string text = captured_.str();
    return text.substr(0, text.find('\n'));
  }

 private:
  static std::mutex& mutex() {
    static std::mutex m;  // OpenMesh's streams are process-wide
    return m;
  }
  std::lock_guard<std::mutex> lock_;
  std::ostringstream captured_;
  bool cerr_was_connected_;
  bool log_enabled_;
  bool out_enabled_;
};

struct ObjCounts {
  size_t vertices = 0;
  size_t faces = 0;
};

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

// Checks every `v` and `f` line; throws InputError naming the line on the first problem.
ObjCounts check_obj_lines(const std::vector<uint8_t>& bytes, const std::string& file) {
  const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  ObjCounts counts;
  size_t line_number = 0;
  for (size_t start = 0; start < text.size();) {
    size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    start = end + 1;
    ++line_number;
    if (const size_t comment = line.find('#'); comment != std::string_view::npos)
      line = line.substr(0, comment);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    const std::vector<std::string_view> tokens = split_tokens(line);
    if (tokens.empty()) continue;
    const std::string where = "line " + std::to_string(line_number) + ": ";
    if (tokens[0] == "v") {
      if (tokens.size() < 4) throw InputError(file, where + "a vertex needs three coordinates");
      for (size_t k = 1; k < tokens.size(); ++k) {
        float value = 0.0f;
        const auto [end_of_number, error] =
            std::from_chars(tokens[k].data(), tokens[k].data() + tokens[k].size(), value);
        if (error != std::errc() || end_of_number != tokens[k].data() + tokens[k].size())
          throw InputError(file, where + "vertex value '" + std::string(tokens[k]) + "' is not a number");
        if (!std::isfinite(value))
          throw InputError(file,
                           where + "vertex value '" + std::string(tokens[k]) + "' is not a finite number");
      }
      ++counts.vertices;
    } else if (tokens[0] == "f") {
      if (tokens.size() < 4) throw InputError(file, where + "a face needs at least three corners");
      for (size_t k = 1; k < tokens.size(); ++k) {
        const std::string_view corner = tokens[k].substr(0, tokens[k].find('/'));
        int64_t index = 0;
        const auto [end_of_number, error] =
            std::from_chars(corner.data(), corner.data() + corner.size(), index);
        if (error != std::errc() || end_of_number != corner.data() + corner.size() || index == 0)
          throw InputError(file, where + "bad face corner '" + std::string(tokens[k]) + "'");
        const int64_t absolute = index < 0 ? int64_t(counts.vertices) + index + 1 : index;
        if (absolute < 1 || absolute > int64_t(counts.vertices))
          throw InputError(file, where + "face refers to vertex " + std::to_string(index) + ", but only " +
                                     std::to_string(counts.vertices) + " vertices are defined before it");
      }
      ++counts.faces;
    }
  }
  return counts;
}

}  // namespace

PolygonSoup read_obj(const std::vector<uint8_t>& bytes, const std::string& file) {
  if (contains_binary_data(bytes)) throw InputError(file, "binary data, not a text OBJ file");
  const ObjCounts counts = check_obj_lines(bytes, file);
  if (counts.faces == 0)
    throw InputError(file, counts.vertices == 0 ? "no vertices and no faces: not an OBJ model" : "no faces");

  ObjMesh mesh;
  mesh.request_vertex_colors();
  mesh.request_vertex_normals();
  OpenMesh::IO::Options options = OpenMesh::IO::Options::VertexColor | OpenMesh::IO::Options::VertexNormal;
  std::istringstream stream(std::string(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
  {
    CapturedOpenMeshMessages messages;
    if (!OpenMesh::IO::read_mesh(mesh, stream, "obj", options)) {
      const std::string why = messages.first_line();
      throw InputError(file, "unreadable OBJ" + (why.empty() ? std::string() : ": " + why));
    }
  }
  // OpenMesh duplicates the vertices of non-manifold faces, so it may hold more vertices, never fewer.
  if (mesh.n_vertices() < counts.vertices || mesh.n_faces() > counts.faces)
    throw InputError(file, "unreadable OBJ: " + std::to_string(counts.vertices) + " vertices and " +
                               std::to_string(counts.faces) + " faces in the file, " +
                               std::to_string(mesh.n_vertices()) + " and " + std::to_string(mesh.n_faces()) +
                               " read");

  PolygonSoup soup;
  soup.faces_dropped = counts.faces - mesh.n_faces();  // OpenMesh refuses faces that repeat a vertex
  const bool has_colors = options.check(OpenMesh::IO::Options::VertexColor);
  const bool has_normals = options.check(OpenMesh::IO::Options::VertexNormal);
  soup.positions.reserve(mesh.n_vertices());
  float largest_color = 0.0f;
  for (const auto vertex : mesh.vertices()) {
    const auto& p = mesh.point(vertex);
    soup.positions.emplace_back(p[0], p[1], p[2]);
    if (has_normals) {
      const auto& n = mesh.normal(vertex);
      soup.normals.emplace_back(n[0], n[1], n[2]);
    }
    if (has_colors) {
      const auto& c = mesh.color(vertex);
      soup.colors.emplace_back(c[0], c[1], c[2], 1.0f);
      largest_color = std::max({largest_color, c[0], c[1], c[2]});
    }
  }
  // Some exporters write OBJ colours as 0..255: take them as stored value / 255.
  if (largest_color > 1.0f)
    for (glm::vec4& c : soup.colors) c = glm::vec4(glm::vec3(c) / 255.0f, 1.0f);
  for (const auto face : mesh.faces()) {
    uint32_t size = 0;
    for (const auto vertex : mesh.fv_range(face)) {
      soup.corners.push_back(vertex.idx());
      ++size;
    }
    soup.face_sizes.push_back(size);
  }
  return soup;
}

}  // namespace relievo
