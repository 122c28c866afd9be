#include "mesh/gltf_input.h"

#include <cctype>
#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>

#include "core/error.h"

namespace relievo {

namespace {

uint32_t load_le32(const uint8_t* p) {
  return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
}

constexpr uint32_t kGlbMagic = 0x46546C67;   // "glTF"
constexpr uint32_t kChunkJson = 0x4E4F534A;  // "JSON"
constexpr uint32_t kChunkBin = 0x004E4942;   // "BIN\0"

// tinygltf stores indices (and sparse counts and offsets) in `int`, so larger values would wrap.
constexpr uint64_t kMaxIndex = uint64_t(std::numeric_limits<int32_t>::max());
// Counts, offsets and lengths in size_t: any value a double holds exactly is accepted here; the reader
// checks them against the bytes that exist.
constexpr uint64_t kMaxSize = uint64_t(1) << 53;

using Json = nlohmann::json;

class JsonChecker {
 public:
  explicit JsonChecker(const std::string& file) : file_(file) {}

  void check(const Json& root) {
    if (!root.is_object()) fail("the top level is not a JSON object");
    for (const auto& [i, a] : items(root, "accessors")) accessor(a, "accessor " + i);
    for (const auto& [i, v] : items(root, "bufferViews")) {
      const std::string where = "buffer view " + i;
      integer(v, "buffer", kMaxIndex, where, true);
      integer(v, "byteOffset", kMaxSize, where);
      integer(v, "byteLength", kMaxSize, where, true);
      integer(v, "byteStride", 252, where);
    }
    for (const auto& [i, b] : items(root, "buffers")) {
      const std::string where = "buffer " + i;
      integer(b, "byteLength", kMaxSize, where, true);
      if (b.at("byteLength").get<uint64_t>() < 1) fail(where + ": byteLength must be at least 1");
      uri(b, where);
    }
    // An image URI that may not be opened is not an error: the image is skipped with a warning (and
    // load_gltf.cpp's file access refuses it all the same).
    for (const auto& [i, image] : items(root, "images")) {
      const auto it = image.find("uri");
      if (it != image.end() && !it->is_string()) fail("image " + i + " uri is not a string");
      integer(image, "bufferView", kMaxIndex, "image " + i);
    }
    for (const auto& [i, n] : items(root, "nodes")) {
      integer(n, "mesh", kMaxIndex, "node " + i);
      index_list(n, "children", "node " + i);
    }
    for (const auto& [i, s] : items(root, "scenes")) index_list(s, "nodes", "scene " + i);
    integer(root, "scene", kMaxIndex, "the file");
    for (const auto& [i, m] : items(root, "meshes")) mesh(m, "mesh " + i);
  }

 private:
  [[noreturn]] void fail(const std::string& reason) const {
    throw InputError(file_, "invalid glTF: " + reason);
  }

  // The elements of root[key] with their positions as text; root[key] must be an array of objects.
  std::vector<std::pair<std::string, const Json&>> items(const Json& root, const char* key) const {
    std::vector<std::pair<std::string, const Json&>> out;
    const auto it = root.find(key);
    if (it == root.end()) return out;
    if (!it->is_array()) fail(std::string("'") + key + "' is not an array");
    for (size_t i = 0; i < it->size(); ++i) {
      if (!(*it)[i].is_object()) fail(std::string(key) + " " + std::to_string(i) + " is not an object");
      out.emplace_back(std::to_string(i), (*it)[i]);
    }
    return out;
  }

  void value_in_range(const Json& v, uint64_t max, const std::string& what) const {
    if (!v.is_number_unsigned() && !(v.is_number_integer() && v.get<int64_t>() >= 0))
      fail(what + " is not a non-negative integer");
    if (v.get<uint64_t>() > max)
      fail(what + " is " + std::to_string(v.get<uint64_t>()) + ", above " + std::to_string(max));
  }

  void integer(const Json& object, const char* key, uint64_t max, const std::string& where,
               bool required = false) const {
    const auto it = object.find(key);
    if (it == object.end()) {
      if (required) fail(where + " has no " + key);
      return;
    }
    value_in_range(*it, max, where + " " + key);
  }

  void index_list(const Json& object, const char* key, const std::string& where) const {
    const auto it = object.find(key);
    if (it == object.end()) return;
    if (!it->is_array()) fail(where + " " + key + " is not an array");
    for (const Json& v : *it) value_in_range(v, kMaxIndex, where + " " + key + " entry");
  }

  void accessor(const Json& a, const std::string& where) const {
    integer(a, "bufferView", kMaxIndex, where);
    integer(a, "byteOffset", kMaxSize, where);
    integer(a, "componentType", kMaxIndex, where, true);
    integer(a, "count", kMaxSize, where, true);
    const auto sparse = a.find("sparse");
    if (sparse == a.end()) return;
    if (!sparse->is_object()) fail(where + " sparse is not an object");
    integer(*sparse, "count", kMaxIndex, where + " sparse", true);
    for (const char* part : {"indices", "values"}) {
      const auto it = sparse->find(part);
      const std::string part_where = where + " sparse " + part;
      if (it == sparse->end() || !it->is_object()) fail(part_where + " is missing");
      integer(*it, "bufferView", kMaxIndex, part_where, true);
      integer(*it, "byteOffset", kMaxIndex, part_where);
      integer(*it, "componentType", kMaxIndex, part_where);
    }
  }

  void mesh(const Json& m, const std::string& where) const {
    for (const auto& [i, p] : items(m, "primitives")) {
      const std::string primitive = where + " primitive " + i;
      integer(p, "indices", kMaxIndex, primitive);
      integer(p, "mode", kMaxIndex, primitive);
      const auto attributes = p.find("attributes");
      if (attributes == p.end()) continue;
      if (!attributes->is_object()) fail(primitive + " attributes is not an object");
      for (const auto& [name, v] : attributes->items()) value_in_range(v, kMaxIndex, primitive + " " + name);
    }
  }

  void uri(const Json& object, const std::string& where) const {
    const auto it = object.find("uri");
    if (it == object.end()) return;
    if (!it->is_string()) fail(where + " uri is not a string");
    const std::string& text = it->get_ref<const std::string&>();
    const std::string problem = resource_uri_problem(text);
    if (!problem.empty())
      throw InputError(file_, where + " uri '" + printable_excerpt(text, 80) + "' is refused: " + problem);
  }

  const std::string& file_;
};

std::string percent_decoded(std::string_view text) {
  std::string out;
  for (size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '%' && i + 2 < text.size() && std::isxdigit(static_cast<unsigned char>(text[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(text[i + 2]))) {
      out += char(std::stoi(std::string(text.substr(i + 1, 2)), nullptr, 16));
      i += 2;
    } else {
      out += text[i];
    }
  }
  return out;
}

}  // namespace

std::string_view glb_json_chunk(const std::vector<uint8_t>& bytes, const std::string& file) {
  const auto fail = [&](const std::string& reason) { throw InputError(file, "invalid GLB: " + reason); };
  if (bytes.size() < 20) fail("shorter than the 12-byte header and one chunk header");
  if (load_le32(bytes.data()) != kGlbMagic) fail("it does not start with 'glTF'");
  if (load_le32(bytes.data() + 4) != 2)
    fail("version " + std::to_string(load_le32(bytes.data() + 4)) + ", expected 2");
  const uint64_t length = load_le32(bytes.data() + 8);
  if (length != bytes.size())
    fail("the header declares " + std::to_string(length) + " bytes, the file has " +
         std::to_string(bytes.size()));
  uint64_t at = 12;
  std::string_view json;
  for (int chunk = 0; at < length; ++chunk) {
    if (length - at < 8) fail("chunk " + std::to_string(chunk) + " has an incomplete header");
    const uint64_t chunk_length = load_le32(bytes.data() + at);
    const uint32_t type = load_le32(bytes.data() + at + 4);
    at += 8;
    const std::string what =
        "chunk " + std::to_string(chunk) + " (" + std::to_string(chunk_length) + " bytes)";
    if (chunk_length > length - at) fail(what + " runs past the end of the file");
    if (chunk_length % 4 != 0) fail(what + " is not a multiple of 4 bytes long");
    if (chunk == 0 && (type != kChunkJson || chunk_length == 0)) fail("the first chunk is not a JSON chunk");
    if (chunk > 0 && type == kChunkJson) fail("more than one JSON chunk");
    if (chunk == 1 && type != kChunkBin) fail("the chunk after the JSON chunk is not a BIN chunk");
    if (chunk > 1 && type == kChunkBin) fail("more than one BIN chunk");
    if (type == kChunkBin && chunk_length < 4) fail("the BIN chunk is shorter than 4 bytes");
    if (chunk == 0) json = std::string_view(reinterpret_cast<const char*>(bytes.data()) + at, chunk_length);
    at += chunk_length;
  }
  return json;
}

void check_json_depth(std::string_view json, const std::string& file) {
  size_t depth = 0;
  bool in_string = false;
  for (size_t i = 0; i < json.size(); ++i) {
    const char c = json[i];
    if (in_string) {
      if (c == '\\')
        ++i;  // the escaped character cannot end the string
      else if (c == '"')
        in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth)
        throw InputError(
            file, "invalid glTF: JSON nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
}

void check_gltf_json(std::string_view json, const std::string& file) {
  const Json root = Json::parse(json.begin(), json.end(), nullptr, false);
  if (root.is_discarded()) throw InputError(file, "invalid glTF: the JSON does not parse");
  JsonChecker(file).check(root);
}

std::string resource_uri_problem(std::string_view uri) {
  if (uri.starts_with("data:")) return {};
  const std::string path = percent_decoded(uri);
  if (path.empty()) return "empty";
  for (const char c : path)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) return "it contains control bytes";
  if (path.find('\\') != std::string::npos) return "backslashes are not allowed";
  if (path.front() == '/') return "an absolute path; resources must lie inside the model's folder";
  const size_t colon = path.find(':');
  if (colon != std::string::npos && path.find('/') > colon)
    return "a URI scheme or drive letter; only data URIs and relative paths are read";
  for (size_t start = 0;;) {
    const size_t end = path.find('/', start);
    const std::string_view name =
        std::string_view(path).substr(start, end == std::string::npos ? end : end - start);
    if (name.empty() || name == "." || name == "..")
      return "'.', '..' and empty path parts are not allowed; resources must lie inside the model's folder";
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return {};
}

}  // namespace relievo
