// A tiny glTF writer for tests: builds the JSON and an embedded base64 buffer by hand, so the loader is
// tested against files it did not write itself.
#pragma once

#include <cstdint>
#include <cstring>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace relievo::test {

class GltfTestBuilder {
 public:
  /// Appends raw values as a buffer view (4-byte aligned) and an accessor over it; returns the accessor.
  template <class T>
  int accessor(const std::vector<T>& values, int component_type, const char* type, size_t components,
               bool normalized = false) {
    while (buffer_.size() % 4 != 0) buffer_.push_back(0);
    const size_t offset = buffer_.size();
    buffer_.resize(offset + values.size() * sizeof(T));
    std::memcpy(buffer_.data() + offset, values.data(), values.size() * sizeof(T));
    json_["bufferViews"].push_back(
        {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", values.size() * sizeof(T)}});
    nlohmann::json a = {{"bufferView", json_["bufferViews"].size() - 1},
                        {"componentType", component_type},
                        {"count", values.size() / components},
                        {"type", type}};
    if (normalized) a["normalized"] = true;
    json_["accessors"].push_back(a);
    return int(json_["accessors"].size() - 1);
  }

  /// Appends raw bytes (an image file, say) as a buffer view; returns the view.
  int view(const std::vector<uint8_t>& bytes) {
    while (buffer_.size() % 4 != 0) buffer_.push_back(0);
    const size_t offset = buffer_.size();
    buffer_.insert(buffer_.end(), bytes.begin(), bytes.end());
    json_["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bytes.size()}});
    return int(json_["bufferViews"].size() - 1);
  }

  /// Appends an entry to a top-level array ("images", "textures", "samplers", "materials", …); returns
  /// its index.
  int add(const char* array, const nlohmann::json& entry) {
    json_[array].push_back(entry);
    return int(json_[array].size() - 1);
  }

  /// The primitive of a mesh, to set its "material" or more attributes.
  nlohmann::json& primitive(int mesh, int index = 0) { return json_["meshes"][size_t(mesh)]["primitives"][size_t(index)]; }

  /// Adds a mesh of one primitive; returns the mesh index.
  int mesh(const nlohmann::json& attributes, int indices, int mode = 4) {
    nlohmann::json primitive = {{"attributes", attributes}, {"mode", mode}};
    if (indices >= 0) primitive["indices"] = indices;
    json_["meshes"].push_back({{"primitives", nlohmann::json::array({primitive})}});
    return int(json_["meshes"].size() - 1);
  }

  /// Adds a node (any of "mesh", "translation", "rotation", "scale", "matrix", "children"); returns it.
  int node(const nlohmann::json& fields) {
    json_["nodes"].push_back(fields);
    return int(json_["nodes"].size() - 1);
  }

  /// The finished file text; `scene_nodes` empty means no "scenes" entry at all.
  std::string text(const std::vector<int>& scene_nodes) const {
    nlohmann::json json = document(scene_nodes);
    json["buffers"] = {
        {{"byteLength", buffer_.size()}, {"uri", "data:application/octet-stream;base64," + base64(buffer_)}}};
    return json.dump();
  }

  /// The finished file as GLB: the JSON chunk and the buffer as the binary chunk.
  std::vector<uint8_t> glb(const std::vector<int>& scene_nodes) const {
    nlohmann::json json = document(scene_nodes);
    json["buffers"] = {{{"byteLength", buffer_.size()}}};
    std::string text = json.dump();
    while (text.size() % 4 != 0) text += ' ';
    std::vector<uint8_t> binary = buffer_;
    while (binary.size() % 4 != 0) binary.push_back(0);
    std::vector<uint8_t> out;
    const auto word = [&out](uint32_t v) {
      for (int k = 0; k < 4; ++k) out.push_back(uint8_t(v >> (8 * k)));
    };
    word(0x46546C67u);  // "glTF"
    word(2);
    word(uint32_t(12 + 8 + text.size() + 8 + binary.size()));
    word(uint32_t(text.size()));
    word(0x4E4F534Au);  // "JSON"
    out.insert(out.end(), text.begin(), text.end());
    word(uint32_t(binary.size()));
    word(0x004E4942u);  // "BIN"
    out.insert(out.end(), binary.begin(), binary.end());
    return out;
  }

  /// Base64 of bytes (for data URIs).
  static std::string base64(const std::vector<uint8_t>& bytes) {
    static const char* const digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (size_t i = 0; i < bytes.size(); i += 3) {
      const uint32_t chunk = (uint32_t(bytes[i]) << 16) |
                             (i + 1 < bytes.size() ? uint32_t(bytes[i + 1]) << 8 : 0u) |
                             (i + 2 < bytes.size() ? uint32_t(bytes[i + 2]) : 0u);
      out += digits[(chunk >> 18) & 63];
      out += digits[(chunk >> 12) & 63];
      out += i + 1 < bytes.size() ? digits[(chunk >> 6) & 63] : '=';
      out += i + 2 < bytes.size() ? digits[chunk & 63] : '=';
    }
    return out;
  }

 private:
  nlohmann::json document(const std::vector<int>& scene_nodes) const {
    nlohmann::json json = json_;
    json["asset"] = {{"version", "2.0"}};
    if (!scene_nodes.empty()) {
      json["scenes"] = {{{"nodes", scene_nodes}}};
      json["scene"] = 0;
    }
    return json;
  }

  nlohmann::json json_ = nlohmann::json::object();
  std::vector<uint8_t> buffer_;
};

}  // namespace relievo::test
