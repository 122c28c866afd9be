// glTF files of a textured quad for the appearance tests, written with GltfTestBuilder.
#pragma once

#include <string>
#include <vector>

#include "core/png.h"
#include "gltf_test_builder.h"

namespace relievo::test {

/// The quad [-1, 1]² facing +z with TEXCOORD_0 spanning the image once ((-1, -1) at the image's
/// bottom-left, uv (0, 1)). With `split`, its two triangles are two primitives (lower-right first)
/// so each can carry its own material. Returns the mesh; add a node and materials yourself.
inline int add_textured_quad(GltfTestBuilder& b, bool split = false) {
  const int positions = b.accessor(std::vector<float>{-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0}, 5126, "VEC3", 3);
  const int uv = b.accessor(std::vector<float>{0, 1, 1, 1, 1, 0, 0, 0}, 5126, "VEC2", 2);
  const nlohmann::json attributes = {{"POSITION", positions}, {"TEXCOORD_0", uv}};
  if (!split) return b.mesh(attributes, b.accessor(std::vector<uint16_t>{0, 1, 2, 0, 2, 3}, 5123, "SCALAR", 1));
  const int mesh = b.mesh(attributes, b.accessor(std::vector<uint16_t>{0, 1, 2}, 5123, "SCALAR", 1));
  b.primitive(mesh, 1) = {{"attributes", attributes},
                          {"mode", 4},
                          {"indices", b.accessor(std::vector<uint16_t>{0, 2, 3}, 5123, "SCALAR", 1)}};
  return mesh;
}

/// A material whose base colour reads texture `texture` (with optional textureInfo extensions).
inline nlohmann::json textured_material(int texture, const nlohmann::json& factor = {1, 1, 1, 1},
                                        const nlohmann::json& extensions = nullptr) {
  nlohmann::json info = {{"index", texture}};
  if (!extensions.is_null()) info["extensions"] = extensions;
  return {{"name", "textured"}, {"pbrMetallicRoughness", {{"baseColorTexture", info}, {"baseColorFactor", factor}}}};
}

/// An image entry as a data URI holding the PNG of `image`.
inline nlohmann::json data_uri_image(const Image<glm::u8vec4>& image) {
  return {{"uri", "data:image/png;base64," + GltfTestBuilder::base64(encode_png(image))}};
}

}  // namespace relievo::test
