// tinygltf (the Debian shared library; no TINYGLTF_IMPLEMENTATION here) parses the materials; this file
// turns them into MeshMaterial / MeshTexture data. tinygltf itself decodes no image here: the loader hands over
// the bytes, which texture.cpp decodes with its own limits.
#include "mesh/gltf_materials.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>
#include <sstream>
#include <system_error>

#include "core/error.h"
#include "mesh/texture.h"

namespace relievo {

namespace {

namespace fs = std::filesystem;

TextureWrap wrap_mode(int gl) {
  switch (gl) {
    case TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE:
      return TextureWrap::clamp;
    case TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT:
      return TextureWrap::mirror;
    default:
      return TextureWrap::repeat;
  }
}

TextureFilter filter_mode(int gl) {
  switch (gl) {
    case TINYGLTF_TEXTURE_FILTER_NEAREST:
    case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_NEAREST:
    case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_LINEAR:
      return TextureFilter::nearest;
    default:
      return TextureFilter::linear;
  }
}

bool number_array(const tinygltf::Value& object, const char* key, double out[2]) {
  if (!object.Has(key)) return false;
  const tinygltf::Value& array = object.Get(key);
  if (!array.IsArray() || array.ArrayLen() != 2) return false;
  for (int k = 0; k < 2; ++k) {
    if (!array.Get(k).IsNumber()) return false;
    out[k] = array.Get(k).GetNumberAsDouble();
  }
  return std::isfinite(out[0]) && std::isfinite(out[1]);
}

// The KHR_texture_transform of a textureInfo (or normalTextureInfo), if any; its texCoord override goes
// to *texcoord.
template <class Info>
void read_transform(const Info& info, TextureTransform* transform, int* texcoord) {
  const auto it = info.extensions.find("KHR_texture_transform");
  if (it == info.extensions.end() || !it->second.IsObject()) return;
  const tinygltf::Value& t = it->second;
  double pair[2];
  if (number_array(t, "offset", pair)) transform->offset = {float(pair[0]), float(pair[1])};
  if (number_array(t, "scale", pair)) transform->scale = {float(pair[0]), float(pair[1])};
  if (t.Has("rotation") && t.Get("rotation").IsNumber()) {
    const double r = t.Get("rotation").GetNumberAsDouble();
    if (std::isfinite(r)) transform->rotation = float(r);
  }
  if (t.Has("texCoord") && t.Get("texCoord").IsInt()) *texcoord = std::max(0, t.Get("texCoord").GetNumberAsInt());
}

// The texture-coordinate set a textureInfo reads.
template <class Info>
int texcoord_of(const Info& info) {
  TextureTransform transform;
  int texcoord = std::max(0, info.texCoord);
  read_transform(info, &transform, &texcoord);
  return texcoord;
}

// The wrap modes and filters of a texture's sampler (the defaults without one).
void read_sampler(const tinygltf::Model& model, const tinygltf::Texture& texture, TextureWrap* wrap_s,
                  TextureWrap* wrap_t, TextureFilter* mag, TextureFilter* min) {
  if (texture.sampler < 0 || size_t(texture.sampler) >= model.samplers.size()) return;
  const tinygltf::Sampler& sampler = model.samplers[size_t(texture.sampler)];
  *wrap_s = wrap_mode(sampler.wrapS);
  *wrap_t = wrap_mode(sampler.wrapT);
  if (mag) *mag = filter_mode(sampler.magFilter);
  if (min) *min = filter_mode(sampler.minFilter);
}

glm::vec4 base_color_factor(const std::vector<double>& factor) {
  glm::vec4 color(1.0f);
  if (factor.size() == 4)
    for (int k = 0; k < 4; ++k)
      if (std::isfinite(factor[size_t(k)])) color[k] = float(std::clamp(factor[size_t(k)], 0.0, 1.0));
  return color;
}

}  // namespace

GltfImages::GltfImages(fs::path folder) : folder_(folder.empty() ? fs::path(".") : std::move(folder)) {}

bool GltfImages::capture(void* self, int index, const unsigned char* bytes, int size) {
  GltfImages& images = *static_cast<GltfImages*>(self);
  if (index < 0 || bytes == nullptr || size <= 0) return true;
  if (size_t(index) >= images.captured_.size()) images.captured_.resize(size_t(index) + 1);
  images.captured_[size_t(index)].assign(bytes, bytes + size);
  return true;
}

void GltfImages::attach(tinygltf::TinyGLTF* loader) {
  loader->SetImageLoader(
      [](tinygltf::Image* image, const int index, std::string*, std::string*, int, int, const unsigned char* bytes,
         int size, void* self) {
        // Images in buffer views are read by image_bytes, bounds-checked: tinygltf passes them unchecked.
        if (image->bufferView >= 0) return true;
        return capture(self, index, bytes, size);
      },
      this);
}

std::vector<uint8_t> GltfImages::image_bytes(const tinygltf::Model& model, int index, std::string* problem) const {
  const tinygltf::Image& image = model.images[size_t(index)];
  if (image.bufferView >= 0) {
    if (size_t(image.bufferView) >= model.bufferViews.size()) {
      *problem = "refers to a missing buffer view";
      return {};
    }
    const tinygltf::BufferView& view = model.bufferViews[size_t(image.bufferView)];
    if (view.buffer < 0 || size_t(view.buffer) >= model.buffers.size()) {
      *problem = "refers to a missing buffer";
      return {};
    }
    const std::vector<unsigned char>& buffer = model.buffers[size_t(view.buffer)].data;
    if (view.byteOffset > buffer.size() || view.byteLength > buffer.size() - view.byteOffset) {
      *problem = "buffer view runs past the end of its buffer";
      return {};
    }
    return {buffer.begin() + std::ptrdiff_t(view.byteOffset),
            buffer.begin() + std::ptrdiff_t(view.byteOffset + view.byteLength)};
  }
  if (size_t(index) < captured_.size() && !captured_[size_t(index)].empty()) return captured_[size_t(index)];
  // tinygltf read nothing: the reason is the file rule's, or the file is gone.
  *problem = texture_path_problem(folder_, image.uri);
  if (problem->empty()) *problem = "texture '" + image.uri + "' could not be read";
  return {};
}

int GltfImages::texture_of_image(const tinygltf::Model& model, int source, bool color, PolygonSoup* soup,
                                 std::map<std::pair<int, bool>, int>* decoded_images) const {
  const auto known = decoded_images->find({source, color});
  if (known != decoded_images->end()) return known->second;
  std::string problem;
  const std::vector<uint8_t> bytes = image_bytes(model, source, &problem);
  DecodedTexture decoded;
  if (problem.empty()) decoded = decode_texture(bytes.data(), bytes.size());
  if (problem.empty() && !decoded.ok()) problem = decoded.problem;
  const tinygltf::Image& image = model.images[size_t(source)];
  const std::string name = image.uri.empty() || image.uri.rfind("data:", 0) == 0
                               ? "image " + std::to_string(source) + (image.name.empty() ? "" : " '" + image.name + "'")
                               : image.uri;
  int index = -1;
  if (!problem.empty()) {
    soup->warnings.push_back(name + ": " + problem + "; materials using it keep their colour factor");
  } else {
    index = int(soup->textures.size());
    MeshTexture texture{name, std::move(decoded.image), {}};
    texture.color = color;
    soup->textures.push_back(std::move(texture));
  }
  (*decoded_images)[{source, color}] = index;
  return index;
}

int GltfImages::texture_of(const tinygltf::Model& model, int index, bool color, const std::string& label,
                           PolygonSoup* soup, std::map<std::pair<int, bool>, int>* decoded_images) const {
  if (index < 0) return -1;
  if (size_t(index) >= model.textures.size()) {
    soup->warnings.push_back(label + " refers to missing texture " + std::to_string(index));
    return -1;
  }
  const int source = model.textures[size_t(index)].source;
  if (source < 0 || size_t(source) >= model.images.size()) {
    soup->warnings.push_back(label + (color ? ": its base-colour texture has no image; using its colour factor"
                                            : ": its normal texture has no image; left out"));
    return -1;
  }
  return texture_of_image(model, source, color, soup, decoded_images);
}

void GltfImages::read_materials(const tinygltf::Model& model, PolygonSoup* soup) const {
  std::map<std::pair<int, bool>, int> decoded_images;  // (image, colour) → texture index, -1 = failed
  for (const tinygltf::Material& m : model.materials) {
    MeshMaterial material;
    material.name = m.name;
    material.base_color = base_color_factor(m.pbrMetallicRoughness.baseColorFactor);
    const tinygltf::TextureInfo& info = m.pbrMetallicRoughness.baseColorTexture;
    material.texcoord = std::max(0, info.texCoord);
    read_transform(info, &material.transform, &material.texcoord);
    const std::string label = "material '" + m.name + "'";
    if (info.index >= 0 && size_t(info.index) < model.textures.size())
      read_sampler(model, model.textures[size_t(info.index)], &material.wrap_s, &material.wrap_t,
                   &material.mag_filter, &material.min_filter);
    material.texture = texture_of(model, info.index, true, label, soup, &decoded_images);
    const tinygltf::NormalTextureInfo& normal = m.normalTexture;
    NormalMap& map = material.normal_map;
    map.texcoord = std::max(0, normal.texCoord);
    read_transform(normal, &map.transform, &map.texcoord);
    if (std::isfinite(normal.scale)) map.scale = float(normal.scale);
    if (normal.index >= 0 && size_t(normal.index) < model.textures.size())
      read_sampler(model, model.textures[size_t(normal.index)], &map.wrap_s, &map.wrap_t, nullptr, nullptr);
    map.texture = texture_of(model, normal.index, false, label, soup, &decoded_images);
    soup->materials.push_back(std::move(material));
  }
}

std::string GltfImages::without_image_warnings(const std::string& warnings) {
  std::istringstream in(warnings);
  std::string kept;
  // Buffers are required, so tinygltf reports their file problems as errors: the file lines among its
  // warnings are about images.
  for (std::string line_text; std::getline(in, line_text);) {
    if (line_text.find("for image[") != std::string::npos || line_text.rfind("File not found : ", 0) == 0 ||
        line_text.rfind("File read error : ", 0) == 0 || line_text.rfind("File is empty : ", 0) == 0)
      continue;
    kept += line_text + "\n";
  }
  return kept;
}

int gltf_texcoord_sets(const tinygltf::Model& model) {
  int sets = 0;
  for (const tinygltf::Material& m : model.materials) {
    if (m.pbrMetallicRoughness.baseColorTexture.index >= 0)
      sets = std::max(sets, texcoord_of(m.pbrMetallicRoughness.baseColorTexture) + 1);
    if (m.normalTexture.index >= 0) sets = std::max(sets, texcoord_of(m.normalTexture) + 1);
  }
  return std::min(sets, 8);  // more sets than any exporter writes would only waste memory
}

GltfPrimitiveAppearance::GltfPrimitiveAppearance(const tinygltf::Primitive& primitive, size_t vertices, int sets,
                                                 const AccessorReader& read, const std::string& file,
                                                 const std::string& what)
    : material_(primitive.material) {
  for (int set = 0; set < sets; ++set) {
    std::vector<glm::vec2> uv(vertices, glm::vec2(0.0f));
    const std::string name = "TEXCOORD_" + std::to_string(set);
    const auto it = primitive.attributes.find(name);
    if (it != primitive.attributes.end()) {
      const std::vector<double> values = read(it->second, what + " " + name);
      if (values.size() != 2 * vertices) throw InputError(file, what + ": " + name + " and POSITION counts differ");
      for (size_t i = 0; i < vertices; ++i) uv[i] = glm::vec2(float(values[2 * i]), float(values[2 * i + 1]));
    }
    texcoords_.push_back(std::move(uv));
  }
}

void GltfPrimitiveAppearance::add_face(PolygonSoup* soup, uint64_t a, uint64_t b, uint64_t c) const {
  if (!soup->materials.empty()) soup->face_materials.push_back(material_ < 0 ? UINT32_MAX : uint32_t(material_));
  if (texcoords_.empty()) return;
  soup->extra_corner_texcoords.resize(texcoords_.size() - 1);
  for (size_t set = 0; set < texcoords_.size(); ++set) {
    std::vector<glm::vec2>& out = set == 0 ? soup->corner_texcoords : soup->extra_corner_texcoords[set - 1];
    for (uint64_t v : {a, b, c}) out.push_back(texcoords_[set][v]);
  }
}

}  // namespace relievo
