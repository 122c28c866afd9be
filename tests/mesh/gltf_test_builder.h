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
    nlohmann::json json = json_;
    json["asset"] = {{"version", "2.0"}};
    json["buffers"] = {
        {{"byteLength", buffer_.size()}, {"uri", "data:application/octet-stream;base64," + base64(buffer_)}}};
    if (!scene_nodes.empty()) {
      json["scenes"] = {{{"nodes", scene_nodes}}};
      json["scene"] = 0;
    }
    return json.dump();
  }

 private:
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

  nlohmann::json json_ = nlohmann::json::object();
  std::vector<uint8_t> buffer_;
};

}  // namespace relievo::test
