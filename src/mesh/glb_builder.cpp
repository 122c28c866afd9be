#include "mesh/glb_builder.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <limits>
#include <sstream>

#include "core/error.h"
#include "core/file_io.h"

namespace relievo {

struct GlbBuilder::Impl {
  tinygltf::Model model;
  size_t vertices = 0, triangles = 0;

  Impl() {
    model.asset.version = "2.0";
    model.asset.generator = "Relievo";
    model.buffers.emplace_back();
    model.scenes.emplace_back();
    model.defaultScene = 0;
  }

  std::vector<unsigned char>& bytes() { return model.buffers[0].data; }

  // Appends raw bytes as a new buffer view (4-byte aligned); returns its index.
  int add_view(const void* data, size_t size, int target) {
    std::vector<unsigned char>& buffer = bytes();
    buffer.resize((buffer.size() + 3) & ~size_t(3), 0);
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = buffer.size();
    view.byteLength = size;
    view.target = target;
    const auto* begin = static_cast<const unsigned char*>(data);
    buffer.insert(buffer.end(), begin, begin + size);
    buffer.resize((buffer.size() + 3) & ~size_t(3), 0);  // keeps the GLB chunk free of extra padding
    model.bufferViews.push_back(view);
    return int(model.bufferViews.size() - 1);
  }

  // A COLOR_0 accessor: colours clamped to [0, 1], NaN channels written as 0 (a copy only when needed).
  template <class Color>
  int add_colors(std::span<const Color> colors, int type) {
    const auto outside = [](const Color& c) {
      return glm::any(glm::lessThan(c, Color(0.0f))) || glm::any(glm::greaterThan(c, Color(1.0f))) ||
             !(c == c);
    };
    std::vector<Color> clamped;
    if (std::any_of(colors.begin(), colors.end(), outside)) {
      clamped.assign(colors.begin(), colors.end());
      for (Color& c : clamped)
        for (int k = 0; k < c.length(); ++k) c[k] = c[k] > 0.0f ? std::min(c[k], 1.0f) : 0.0f;
    }
    const std::span<const Color> values = clamped.empty() ? colors : std::span<const Color>(clamped);
    return add_accessor(values, TINYGLTF_COMPONENT_TYPE_FLOAT, type, TINYGLTF_TARGET_ARRAY_BUFFER, false,
                        int(Color::length()));
  }

  template <class T>
  int add_accessor(std::span<const T> values, int component_type, int type, int target, bool with_bounds,
                   int components) {
    tinygltf::Accessor accessor;
    accessor.bufferView = add_view(values.data(), values.size_bytes(), target);
    accessor.componentType = component_type;
    accessor.type = type;
    accessor.count = values.size();
    if (with_bounds) {
      std::vector<double> lo(size_t(components), std::numeric_limits<double>::infinity());
      std::vector<double> hi(size_t(components), -std::numeric_limits<double>::infinity());
      for (const T& v : values)
        for (int c = 0; c < components; ++c) {
          lo[size_t(c)] = std::min(lo[size_t(c)], double(v[c]));
          hi[size_t(c)] = std::max(hi[size_t(c)], double(v[c]));
        }
      accessor.minValues = lo;
      accessor.maxValues = hi;
    }
    model.accessors.push_back(accessor);
    return int(model.accessors.size() - 1);
  }
};

GlbBuilder::GlbBuilder() : impl_(std::make_unique<Impl>()) {}
GlbBuilder::~GlbBuilder() = default;

int GlbBuilder::add_material(const GlbMaterial& m) {
  tinygltf::Material material;
  material.name = m.name;
  material.pbrMetallicRoughness.baseColorFactor = {m.base_color.r, m.base_color.g, m.base_color.b,
                                                   m.base_color.a};
  material.pbrMetallicRoughness.metallicFactor = std::clamp(m.metallic, 0.0f, 1.0f);
  material.pbrMetallicRoughness.roughnessFactor = std::clamp(m.roughness, 0.0f, 1.0f);
  material.pbrMetallicRoughness.baseColorTexture.index = m.base_color_texture;
  material.normalTexture.index = m.normal_texture;
  material.doubleSided = m.double_sided;
  if (m.unlit) {
    material.extensions["KHR_materials_unlit"] = tinygltf::Value(tinygltf::Value::Object());
    std::vector<std::string>& used = impl_->model.extensionsUsed;
    if (std::find(used.begin(), used.end(), "KHR_materials_unlit") == used.end())
      used.push_back("KHR_materials_unlit");
  }
  impl_->model.materials.push_back(material);
  return int(impl_->model.materials.size() - 1);
}

int GlbBuilder::add_png_texture(std::span<const uint8_t> png, const std::string& name) {
  tinygltf::Model& model = impl_->model;
  if (model.samplers.empty()) {
    tinygltf::Sampler sampler;
    sampler.magFilter = TINYGLTF_TEXTURE_FILTER_LINEAR;
    sampler.minFilter = TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_LINEAR;
    sampler.wrapS = sampler.wrapT = TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE;
    model.samplers.push_back(sampler);
  }
  tinygltf::Image image;
  image.name = name;
  image.mimeType = "image/png";
  image.bufferView = impl_->add_view(png.data(), png.size(), 0);  // images take no target
  model.images.push_back(image);
  tinygltf::Texture texture;
  texture.name = name;
  texture.sampler = 0;
  texture.source = int(model.images.size() - 1);
  model.textures.push_back(texture);
  return int(model.textures.size() - 1);
}

int GlbBuilder::add_mesh(const std::string& name, std::span<const GlbPrimitive> primitives) {
  tinygltf::Mesh mesh;
  mesh.name = name;
  for (const GlbPrimitive& p : primitives) {
    const size_t n = p.positions.size();
    const auto optional_ok = [n](size_t size) { return size == 0 || size == n; };
    if (n == 0 || p.indices.empty() || p.indices.size() % 3 != 0 || !optional_ok(p.normals.size()) ||
        !optional_ok(p.tangents.size()) || !optional_ok(p.colors.size()) ||
        !optional_ok(p.colors_rgba.size()) || !optional_ok(p.texcoords.size()) ||
        (!p.colors.empty() && !p.colors_rgba.empty()))
      throw GeometryError("glTF mesh '" + name + "': empty or mis-sized vertex arrays");
    if (n > uint64_t(std::numeric_limits<uint32_t>::max()) ||
        std::any_of(p.indices.begin(), p.indices.end(), [n](uint32_t i) { return i >= n; }))
      throw GeometryError("glTF mesh '" + name + "': vertex index out of range");
    if (p.material >= int(impl_->model.materials.size()))
      throw GeometryError("glTF mesh '" + name + "': unknown material");

    // Room for the primitive's views (each rounded up to 4 bytes) at once, growing geometrically.
    const size_t bytes = p.positions.size_bytes() + p.normals.size_bytes() + p.tangents.size_bytes() +
                         p.colors.size_bytes() + p.colors_rgba.size_bytes() + p.texcoords.size_bytes() +
                         p.indices.size_bytes() + 6 * 4;
    std::vector<unsigned char>& buffer = impl_->bytes();
    if (buffer.size() + bytes > buffer.capacity())
      buffer.reserve(std::max(2 * buffer.capacity(), buffer.size() + bytes));

    tinygltf::Primitive primitive;
    primitive.mode = TINYGLTF_MODE_TRIANGLES;
    primitive.material = p.material;
    constexpr int kFloat = TINYGLTF_COMPONENT_TYPE_FLOAT, kArray = TINYGLTF_TARGET_ARRAY_BUFFER;
    primitive.attributes["POSITION"] =
        impl_->add_accessor(p.positions, kFloat, TINYGLTF_TYPE_VEC3, kArray, true, 3);
    if (!p.normals.empty())
      primitive.attributes["NORMAL"] =
          impl_->add_accessor(p.normals, kFloat, TINYGLTF_TYPE_VEC3, kArray, false, 3);
    if (!p.tangents.empty())
      primitive.attributes["TANGENT"] =
          impl_->add_accessor(p.tangents, kFloat, TINYGLTF_TYPE_VEC4, kArray, false, 4);
    if (!p.colors.empty()) primitive.attributes["COLOR_0"] = impl_->add_colors(p.colors, TINYGLTF_TYPE_VEC3);
    if (!p.colors_rgba.empty())
      primitive.attributes["COLOR_0"] = impl_->add_colors(p.colors_rgba, TINYGLTF_TYPE_VEC4);
    if (!p.texcoords.empty())
      primitive.attributes["TEXCOORD_0"] =
          impl_->add_accessor(p.texcoords, kFloat, TINYGLTF_TYPE_VEC2, kArray, false, 2);
    tinygltf::Accessor indices;
    indices.bufferView =
        impl_->add_view(p.indices.data(), p.indices.size_bytes(), TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    indices.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    indices.type = TINYGLTF_TYPE_SCALAR;
    indices.count = p.indices.size();
    impl_->model.accessors.push_back(indices);
    primitive.indices = int(impl_->model.accessors.size() - 1);
    mesh.primitives.push_back(primitive);
    impl_->vertices += n;
    impl_->triangles += p.indices.size() / 3;
  }
  impl_->model.meshes.push_back(mesh);
  return int(impl_->model.meshes.size() - 1);
}

int GlbBuilder::add_node(const std::string& name, int mesh, glm::vec3 translation,
                         std::span<const int> children) {
  tinygltf::Node node;
  node.name = name;
  node.mesh = mesh;
  if (translation != glm::vec3(0.0f)) node.translation = {translation.x, translation.y, translation.z};
  node.children.assign(children.begin(), children.end());
  impl_->model.nodes.push_back(node);
  return int(impl_->model.nodes.size() - 1);
}

void GlbBuilder::add_root(int node) {
  impl_->model.scenes[0].nodes.push_back(node);
}

namespace {

std::vector<uint8_t> read_file_prefix(const std::filesystem::path& path, size_t count) {
  std::vector<uint8_t> bytes(count);
  FILE* file = std::fopen(path.c_str(), "rb");
  if (!file) return {};
  const size_t got = std::fread(bytes.data(), 1, count, file);
  std::fclose(file);
  bytes.resize(got);
  return bytes;
}

std::string encode_text(const tinygltf::Model& model) {
  std::ostringstream stream(std::ios::binary);
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToStream(&model, stream, false, true) || !stream)
    throw IoError("glTF", "tinygltf could not serialise the model");
  return std::move(stream).str();
}

}  // namespace

std::vector<uint8_t> GlbBuilder::encode() const {
  const std::string text = encode_text(impl_->model);
  return std::vector<uint8_t>(text.begin(), text.end());
}

GlbReport GlbBuilder::counts() const {
  GlbReport report;
  report.nodes = impl_->model.nodes.size();
  report.meshes = impl_->model.meshes.size();
  report.vertices = impl_->vertices;
  report.triangles = impl_->triangles;
  return report;
}

size_t GlbBuilder::write(const std::filesystem::path& path) const {
  // Straight to a temporary sibling (no in-memory copy of the file), checked, then renamed into place.
  AtomicPath atomic(path);
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToFile(&impl_->model, atomic.temporary().string(), true, true, false, true))
    throw IoError(path.string(), "tinygltf could not write the file");
  // tinygltf does not report stream failures: the GLB header's total length must be the file's size.
  std::error_code error;
  const uintmax_t size = std::filesystem::file_size(atomic.temporary(), error);
  uint32_t declared = 0;
  if (!error && size >= 12) {
    const std::vector<uint8_t> header = read_file_prefix(atomic.temporary(), 12);
    if (header.size() == 12) std::memcpy(&declared, header.data() + 8, 4);
  }
  if (error || size < 12 || declared != size) throw IoError(path.string(), "incomplete write (disk full?)");
  atomic.commit();
  return size_t(size);
}

}  // namespace relievo
