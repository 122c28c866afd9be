#include "mesh/glb_builder.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <functional>
#include <limits>
#include <sstream>

#include "core/error.h"
#include "core/file_io.h"
#include "core/memory.h"

namespace relievo {

struct GlbBuilder::Impl {
  using Sink = std::function<void(const unsigned char*, size_t)>;  // receives the binary chunk's bytes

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

  // Starts a buffer view at the buffer's next 4-byte boundary; finish_view closes it. Returns its offset.
  size_t begin_view() {
    std::vector<unsigned char>& buffer = bytes();
    buffer.resize((buffer.size() + 3) & ~size_t(3), 0);
    return buffer.size();
  }
  int finish_view(size_t offset, int target) {
    std::vector<unsigned char>& buffer = bytes();
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = offset;
    view.byteLength = buffer.size() - offset;
    view.target = target;
    buffer.resize((buffer.size() + 3) & ~size_t(3), 0);  // keeps the GLB chunk free of extra padding
    model.bufferViews.push_back(view);
    return int(model.bufferViews.size() - 1);
  }

  // Appends raw bytes as a new buffer view (4-byte aligned); returns its index.
  int add_view(const void* data, size_t size, int target) {
    const size_t offset = begin_view();
    buffer_sink()(static_cast<const unsigned char*>(data), size);
    return finish_view(offset, target);
  }

  // A sink that appends to the held bytes.
  Sink buffer_sink() {
    return [&buffer = bytes()](const unsigned char* data, size_t size) {
      buffer.insert(buffer.end(), data, data + size);
    };
  }

  // Grows the held bytes' storage to at least `capacity`, advised as huge pages before it is written.
  void grow(size_t capacity) {
    std::vector<unsigned char>& buffer = bytes();
    if (capacity <= buffer.capacity()) return;
    buffer.reserve(capacity);
    advise_huge_pages(buffer.data() + buffer.size(), buffer.capacity() - buffer.size());
  }

  // Hands fix(v) for every value to `sink`, through a small block so that no copy of a whole array is made.
  template <class T, class Fix>
  static void emit_fixed(std::span<const T> values, Fix fix, const Sink& sink) {
    constexpr size_t kBlock = 1024;
    T block[kBlock];
    for (size_t first = 0; first < values.size(); first += kBlock) {
      const size_t count = std::min(kBlock, values.size() - first);
      for (size_t i = 0; i < count; ++i) block[i] = fix(values[first + i]);
      sink(reinterpret_cast<const unsigned char*>(block), count * sizeof(T));
    }
  }
  template <class T, class Fix>
  void append_fixed(std::span<const T> values, Fix fix) {
    emit_fixed(values, fix, buffer_sink());
  }

  // A buffer view whose bytes are made from the caller's arrays only when the file is written; it lies
  // after all bytes held here, at `offset` past them.
  struct ReferencedView {
    int view = -1;
    size_t offset = 0;
    std::function<void(const Sink&)> emit;
  };
  std::vector<ReferencedView> referenced;
  size_t referenced_size = 0;     // bytes of all referenced views, each padded to 4
  bool reference_arrays = false;  // add_joined makes referenced views (add_merged_mesh, referenced)

  // A view of `size` bytes made by `emit` at write time.
  int add_referenced_view(size_t size, int target, std::function<void(const Sink&)> emit) {
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteLength = size;
    view.target = target;
    model.bufferViews.push_back(view);
    referenced.push_back({int(model.bufferViews.size() - 1), referenced_size, std::move(emit)});
    referenced_size += (size + 3) & ~size_t(3);
    return int(model.bufferViews.size() - 1);
  }

  // Places the referenced views after the held bytes (their offsets in the file's binary chunk).
  size_t place_referenced_views() {
    const size_t held = bytes().size();
    for (const ReferencedView& r : referenced) model.bufferViews[size_t(r.view)].byteOffset = held + r.offset;
    return held + referenced_size;
  }

  // Writes the binary chunk's contents (held bytes, then the referenced views, each padded to 4).
  void emit_binary(const Sink& sink) const {
    static const unsigned char zeros[4] = {};
    const std::vector<unsigned char>& held = model.buffers[0].data;
    if (!held.empty()) sink(held.data(), held.size());
    for (const ReferencedView& r : referenced) {
      r.emit(sink);
      const size_t size = model.bufferViews[size_t(r.view)].byteLength;
      if (size % 4 != 0) sink(zeros, 4 - size % 4);
    }
  }

  static glm::vec3 unit_normal(const glm::vec3& n) {
    const float length = glm::length(n);
    return length > 0.0f ? n / length : glm::vec3(0.0f, 0.0f, 1.0f);  // NaN lengths too
  }
  template <class Color>
  static Color clamped_color(Color c) {
    for (int k = 0; k < c.length(); ++k) c[k] = c[k] > 0.0f ? std::min(c[k], 1.0f) : 0.0f;  // NaN: 0
    return c;
  }

  int add_float_accessor(size_t view, size_t count, int type) {
    tinygltf::Accessor accessor;
    accessor.bufferView = int(view);
    accessor.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    accessor.type = type;
    accessor.count = count;
    model.accessors.push_back(accessor);
    return int(model.accessors.size() - 1);
  }

  // One attribute of several primitives, one after the other, as one accessor; `get` picks the array of
  // a primitive and `fix` passes each value through (or not). POSITION gets min/max.
  template <class T, class Get, class Fix>
  int add_joined(std::span<const GlbPrimitive> parts, Get get, Fix fix, int type, bool with_bounds) {
    size_t count = 0;
    for (const GlbPrimitive& p : parts) count += get(p).size();
    int view = -1;
    if (reference_arrays) {
      view = add_referenced_view(
          count * sizeof(T), TINYGLTF_TARGET_ARRAY_BUFFER,
          [kept = std::vector<GlbPrimitive>(parts.begin(), parts.end()), get, fix](const Sink& sink) {
            for (const GlbPrimitive& p : kept) emit_fixed(get(p), fix, sink);
          });
    } else {
      const size_t offset = begin_view();
      for (const GlbPrimitive& p : parts) append_fixed(get(p), fix);
      view = finish_view(offset, TINYGLTF_TARGET_ARRAY_BUFFER);
    }
    const int accessor = add_float_accessor(size_t(view), count, type);
    if (with_bounds) {
      std::vector<double> lo(size_t(T::length()), std::numeric_limits<double>::infinity());
      std::vector<double> hi(size_t(T::length()), -std::numeric_limits<double>::infinity());
      for (const GlbPrimitive& p : parts)
        for (const T& v : get(p))
          for (int c = 0; c < T::length(); ++c) {
            lo[size_t(c)] = std::min(lo[size_t(c)], double(v[c]));
            hi[size_t(c)] = std::max(hi[size_t(c)], double(v[c]));
          }
      model.accessors[size_t(accessor)].minValues = lo;
      model.accessors[size_t(accessor)].maxValues = hi;
    }
    return accessor;
  }

  // The indices of several primitives as one accessor, each part's shifted past the vertices before it.
  int add_joined_indices(std::span<const GlbPrimitive> parts) {
    const auto emit_all = [](std::span<const GlbPrimitive> all, const Sink& sink) {
      uint32_t base = 0;
      for (const GlbPrimitive& p : all) {
        emit_fixed(
            p.indices, [base](uint32_t i) { return base + i; }, sink);
        base += uint32_t(p.positions.size());
      }
    };
    size_t count = 0;
    for (const GlbPrimitive& p : parts) count += p.indices.size();
    tinygltf::Accessor indices;
    if (reference_arrays) {
      indices.bufferView = add_referenced_view(count * sizeof(uint32_t), TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER,
                                               [kept = std::vector<GlbPrimitive>(parts.begin(), parts.end()),
                                                emit_all](const Sink& sink) { emit_all(kept, sink); });
    } else {
      const size_t offset = begin_view();
      emit_all(parts, buffer_sink());
      indices.bufferView = finish_view(offset, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    }
    indices.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    indices.type = TINYGLTF_TYPE_SCALAR;
    indices.count = count;
    model.accessors.push_back(indices);
    return int(model.accessors.size() - 1);
  }

  // One primitive made of all parts (same attributes, same material).
  tinygltf::Primitive add_primitive(std::span<const GlbPrimitive> parts) {
    const GlbPrimitive& first = parts.front();
    tinygltf::Primitive primitive;
    primitive.mode = TINYGLTF_MODE_TRIANGLES;
    primitive.material = first.material;
    const auto as_is = [](const auto& v) { return v; };
    primitive.attributes["POSITION"] = add_joined<glm::vec3>(
        parts, [](const GlbPrimitive& p) { return p.positions; }, as_is, TINYGLTF_TYPE_VEC3, true);
    if (!first.normals.empty())
      primitive.attributes["NORMAL"] = add_joined<glm::vec3>(
          parts, [](const GlbPrimitive& p) { return p.normals; }, unit_normal, TINYGLTF_TYPE_VEC3, false);
    if (!first.tangents.empty())
      primitive.attributes["TANGENT"] = add_joined<glm::vec4>(
          parts, [](const GlbPrimitive& p) { return p.tangents; }, as_is, TINYGLTF_TYPE_VEC4, false);
    if (!first.colors.empty())
      primitive.attributes["COLOR_0"] = add_joined<glm::vec3>(
          parts, [](const GlbPrimitive& p) { return p.colors; }, clamped_color<glm::vec3>, TINYGLTF_TYPE_VEC3,
          false);
    if (!first.colors_rgba.empty())
      primitive.attributes["COLOR_0"] = add_joined<glm::vec4>(
          parts, [](const GlbPrimitive& p) { return p.colors_rgba; }, clamped_color<glm::vec4>,
          TINYGLTF_TYPE_VEC4, false);
    if (!first.texcoords.empty())
      primitive.attributes["TEXCOORD_0"] = add_joined<glm::vec2>(
          parts, [](const GlbPrimitive& p) { return p.texcoords; }, as_is, TINYGLTF_TYPE_VEC2, false);
    primitive.indices = add_joined_indices(parts);
    for (const GlbPrimitive& p : parts) {
      vertices += p.positions.size();
      triangles += p.indices.size() / 3;
    }
    return primitive;
  }

  // Makes room for the views of `parts` at once, growing geometrically.
  void reserve_for(std::span<const GlbPrimitive> parts) {
    size_t needed = 0;
    for (const GlbPrimitive& p : parts) needed += GlbBuilder::primitive_bytes(p);
    const std::vector<unsigned char>& buffer = bytes();
    if (buffer.size() + needed > buffer.capacity())
      grow(std::max(2 * buffer.capacity(), buffer.size() + needed));
  }
};

GlbBuilder::GlbBuilder() : impl_(std::make_unique<Impl>()) {}

void GlbBuilder::reserve(size_t bytes) {
  impl_->grow(impl_->bytes().size() + bytes);
}

size_t GlbBuilder::primitive_bytes(const GlbPrimitive& p) {
  const auto padded = [](size_t bytes) { return (bytes + 3) & ~size_t(3); };
  return padded(p.positions.size_bytes()) + padded(p.normals.size_bytes()) + padded(p.tangents.size_bytes()) +
         padded(p.colors.size_bytes()) + padded(p.colors_rgba.size_bytes()) +
         padded(p.texcoords.size_bytes()) + padded(p.indices.size_bytes());
}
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

namespace {

// Throws GeometryError unless the primitive's arrays fit together.
void check_primitive(const GlbPrimitive& p, const std::string& name, size_t materials) {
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
  if (p.material >= int(materials)) throw GeometryError("glTF mesh '" + name + "': unknown material");
}

// Which optional attributes a primitive has.
unsigned attribute_set(const GlbPrimitive& p) {
  return unsigned(!p.normals.empty()) | unsigned(!p.tangents.empty()) << 1 |
         unsigned(!p.colors.empty()) << 2 | unsigned(!p.colors_rgba.empty()) << 3 |
         unsigned(!p.texcoords.empty()) << 4;
}

}  // namespace

int GlbBuilder::add_mesh(const std::string& name, std::span<const GlbPrimitive> primitives) {
  tinygltf::Mesh mesh;
  mesh.name = name;
  for (const GlbPrimitive& p : primitives) {
    check_primitive(p, name, impl_->model.materials.size());
    const std::span<const GlbPrimitive> one(&p, 1);
    impl_->reserve_for(one);
    mesh.primitives.push_back(impl_->add_primitive(one));
  }
  impl_->model.meshes.push_back(mesh);
  return int(impl_->model.meshes.size() - 1);
}

int GlbBuilder::add_merged_mesh(const std::string& name, std::span<const GlbPrimitive> parts,
                                GlbArrays arrays) {
  size_t vertices = 0;
  for (const GlbPrimitive& p : parts) {
    check_primitive(p, name, impl_->model.materials.size());
    if (attribute_set(p) != attribute_set(parts.front()) || p.material != parts.front().material)
      throw GeometryError("glTF mesh '" + name + "': parts differ in attributes or material");
    vertices += p.positions.size();
  }
  if (parts.empty()) throw GeometryError("glTF mesh '" + name + "': no parts");
  if (vertices > uint64_t(std::numeric_limits<uint32_t>::max()))
    throw GeometryError("glTF mesh '" + name + "': more vertices than 32-bit indices reach");
  tinygltf::Mesh mesh;
  mesh.name = name;
  if (arrays == GlbArrays::referenced) {
    impl_->reference_arrays = true;
    try {
      mesh.primitives.push_back(impl_->add_primitive(parts));
    } catch (...) {
      impl_->reference_arrays = false;
      throw;
    }
    impl_->reference_arrays = false;
  } else {
    impl_->reserve_for(parts);
    mesh.primitives.push_back(impl_->add_primitive(parts));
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

constexpr uint32_t kGlbMagic = 0x46546c67;   // "glTF"
constexpr uint32_t kJsonChunk = 0x4e4f534a;  // "JSON"
constexpr uint32_t kBinChunk = 0x004e4942;   // "BIN\0"

// The GLB container around a model: the header and the JSON chunk (padded with spaces) as bytes, then
// the binary chunk's header; the binary buffer itself is written from the model, never copied.
struct GlbParts {
  std::vector<uint8_t> head;  // GLB header + JSON chunk + BIN chunk header (when there is a buffer)
  size_t bin_size = 0;        // bytes of the binary buffer
  size_t bin_padding = 0;     // zero bytes after it
  size_t total = 0;           // file size
};

void put_u32(std::vector<uint8_t>* out, uint32_t v) {
  for (int shift = 0; shift < 32; shift += 8) out->push_back(uint8_t(v >> shift));  // little-endian
}

// tinygltf serialises everything but the buffer (it would copy the buffer whole to write it); the one
// binary buffer is declared by hand, as GLB's first buffer without a uri.
GlbParts glb_parts(tinygltf::Model& model, size_t bin_size) {
  std::string json;
  bool serialised = false;
  {
    // The buffers step aside while tinygltf writes, and come back however it ends.
    struct SetAside {
      std::vector<tinygltf::Buffer>& slot;
      std::vector<tinygltf::Buffer> kept;
      explicit SetAside(std::vector<tinygltf::Buffer>& s) : slot(s) { kept.swap(slot); }
      ~SetAside() { kept.swap(slot); }
      SetAside(const SetAside&) = delete;
      SetAside& operator=(const SetAside&) = delete;
    } aside(model.buffers);
    std::ostringstream stream(std::ios::binary);
    tinygltf::TinyGLTF writer;
    serialised = writer.WriteGltfSceneToStream(&model, stream, false, false) && bool(stream);
    json = std::move(stream).str();
  }
  if (!serialised) throw IoError("glTF", "tinygltf could not serialise the model");
  while (!json.empty() && (json.back() == '\n' || json.back() == ' ')) json.pop_back();
  GlbParts parts;
  parts.bin_size = bin_size;
  if (parts.bin_size > 0) {
    if (json.size() < 2 || json.back() != '}') throw IoError("glTF", "unexpected JSON from tinygltf");
    json.insert(json.size() - 1, std::string(json.size() > 2 ? "," : "") +
                                     "\"buffers\":[{\"byteLength\":" + std::to_string(parts.bin_size) + "}]");
  }
  json.append((4 - json.size() % 4) % 4, ' ');
  parts.bin_padding = (4 - parts.bin_size % 4) % 4;
  parts.total = 12 + 8 + json.size() + (parts.bin_size > 0 ? 8 + parts.bin_size + parts.bin_padding : 0);
  if (parts.total > std::numeric_limits<uint32_t>::max())
    throw IoError("glTF", "the file would exceed the 4 GiB a GLB can hold");
  parts.head.reserve(28 + json.size());
  put_u32(&parts.head, kGlbMagic);
  put_u32(&parts.head, 2);
  put_u32(&parts.head, uint32_t(parts.total));
  put_u32(&parts.head, uint32_t(json.size()));
  put_u32(&parts.head, kJsonChunk);
  parts.head.insert(parts.head.end(), json.begin(), json.end());
  if (parts.bin_size > 0) {
    put_u32(&parts.head, uint32_t(parts.bin_size + parts.bin_padding));
    put_u32(&parts.head, kBinChunk);
  }
  return parts;
}

}  // namespace

std::vector<uint8_t> GlbBuilder::encode() const {
  const GlbParts parts = glb_parts(impl_->model, impl_->place_referenced_views());
  std::vector<uint8_t> out;
  out.reserve(parts.total);
  out.insert(out.end(), parts.head.begin(), parts.head.end());
  if (parts.bin_size > 0) {
    impl_->emit_binary(
        [&out](const unsigned char* data, size_t size) { out.insert(out.end(), data, data + size); });
    out.insert(out.end(), parts.bin_padding, uint8_t(0));
  }
  if (out.size() != parts.total) throw IoError("glTF", "internal error: GLB size mismatch");
  return out;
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
  const GlbParts parts = glb_parts(impl_->model, impl_->place_referenced_views());
  AtomicPath atomic(path);
  std::FILE* file = std::fopen(atomic.temporary().c_str(), "wb");
  if (!file) throw IoError(path.string(), "cannot create the file");
  const unsigned char zeros[4] = {};
  size_t written = 0;
  bool ok = true;
  const auto sink = [&](const unsigned char* data, size_t size) {
    if (ok) ok = std::fwrite(data, 1, size, file) == size;
    written += size;
  };
  sink(parts.head.data(), parts.head.size());
  if (parts.bin_size > 0) {
    impl_->emit_binary(sink);
    sink(zeros, parts.bin_padding);
  }
  ok = std::fflush(file) == 0 && ok;
  ok = std::fclose(file) == 0 && ok;
  if (!ok) throw IoError(path.string(), "incomplete write (disk full?)");
  if (written != parts.total) throw IoError(path.string(), "internal error: GLB size mismatch");
  atomic.commit();
  return parts.total;
}

}  // namespace relievo
