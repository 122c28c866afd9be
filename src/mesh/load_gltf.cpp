// glTF 2.0 / GLB through tinygltf (the Debian shared library; no TINYGLTF_IMPLEMENTATION here).
// tinygltf parses the JSON and decodes buffers but does not check that accessors stay inside their
// buffers, so every accessor read below is bounds-checked first.
#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <limits>

#include "core/error.h"
#include "core/file_io.h"
#include "mesh/gltf_input.h"
#include "mesh/gltf_materials.h"
#include "mesh/polygon_soup.h"

namespace relievo {

namespace {

std::string one_line(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  for (size_t i = 0; (i = text.find('\n', i)) != std::string::npos;) text.replace(i, 1, "; ");
  return text;
}

// tinygltf's file access, confined to regular files inside the model's folder (after symbolic links
// are resolved). tinygltf also looks in the working folder when a resource is not beside the model;
// read_resource refuses what it finds there unless that lies inside the model's folder too. The URIs
// were checked before (check_gltf_json); this is the second line of defence, against links.
struct ResourceFolder {
  std::filesystem::path path;
  std::string file;
  std::string refusal;  // why a resource was refused, reported instead of tinygltf's message
};

bool inside_folder(const std::string& candidate, const ResourceFolder& folder) {
  std::error_code ec;
  const std::filesystem::path base =
      std::filesystem::weakly_canonical(folder.path.empty() ? std::filesystem::path(".") : folder.path, ec);
  if (ec) return false;
  const std::filesystem::path target = std::filesystem::weakly_canonical(candidate, ec);
  if (ec) return false;
  const auto [mismatch, _] = std::mismatch(base.begin(), base.end(), target.begin(), target.end());
  return mismatch == base.end() && target != base;
}

bool resource_exists(const std::string& candidate, void*) {
  std::error_code ec;
  return std::filesystem::exists(candidate, ec);
}

std::string unexpanded_path(const std::string& path, void*) {
  return path;  // tinygltf's default expands shell words ($HOME, ~) in the URI
}

bool read_resource(std::vector<unsigned char>* out, std::string* error, const std::string& candidate,
                   void* user) {
  ResourceFolder& folder = *static_cast<ResourceFolder*>(user);
  try {
    if (!inside_folder(candidate, folder))
      throw InputError(candidate, "resolves outside the model's folder; refused");
    *out = read_file(candidate);
    return true;
  } catch (const InputError& e) {
    if (folder.refusal.empty()) folder.refusal = std::string("resource ") + e.what();
    if (error) *error += e.what();
    return false;
  }
}

bool refuse_write(std::string*, const std::string&, const std::vector<unsigned char>&, void*) {
  return false;
}

int component_count(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR:
      return 1;
    case TINYGLTF_TYPE_VEC2:
      return 2;
    case TINYGLTF_TYPE_VEC3:
      return 3;
    case TINYGLTF_TYPE_VEC4:
      return 4;
    case TINYGLTF_TYPE_MAT2:
      return 4;
    case TINYGLTF_TYPE_MAT3:
      return 9;
    case TINYGLTF_TYPE_MAT4:
      return 16;
    default:
      return 0;
  }
}

size_t component_size(int component_type) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return 2;
    case TINYGLTF_COMPONENT_TYPE_INT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return 4;
    case TINYGLTF_COMPONENT_TYPE_DOUBLE:
      return 8;
    default:
      return 0;
  }
}

// One component as a double; normalised integers map to [0, 1] (unsigned) or [-1, 1] (signed).
double decode(const uint8_t* p, int component_type, bool normalized) {
  const auto load = [p](auto value) {
    std::memcpy(&value, p, sizeof(value));
    return value;
  };
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      const double v = load(int8_t());
      return normalized ? std::max(v / 127.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
      const double v = load(uint8_t());
      return normalized ? v / 255.0 : v;
    }
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      const double v = load(int16_t());
      return normalized ? std::max(v / 32767.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      const double v = load(uint16_t());
      return normalized ? v / 65535.0 : v;
    }
    case TINYGLTF_COMPONENT_TYPE_INT:
      return double(load(int32_t()));
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
      return double(load(uint32_t()));
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return double(load(float()));
    case TINYGLTF_COMPONENT_TYPE_DOUBLE:
      return load(double());
    default:
      return 0.0;
  }
}

class GltfReader {
 public:
  GltfReader(const tinygltf::Model& model, const std::string& file, const GltfImages& images)
      : model_(model), file_(file), texcoord_sets_(gltf_texcoord_sets(model)) {
    images.read_materials(model, &soup_);
  }

  PolygonSoup read() {
    // The sizes are added up over every instance first, so that a file whose instancing or accessor
    // counts would expand past the ceilings is refused before anything is allocated for it.
    if (node_instances() > kMaxNodeInstances)
      fail("the scene has more than " + std::to_string(kMaxNodeInstances) +
           " node instances (nodes shared by many parents multiply)");
    uint64_t vertices = 0, triangles = 0;
    walk([&](int mesh, const glm::dmat4&) {
      const MeshSize size = mesh_size(mesh);
      vertices += size.vertices;
      triangles += size.triangles;
      check_limit(vertices, kMaxVertices, "vertices after instancing", file_);
      check_limit(triangles, kMaxTriangles, "triangles after instancing", file_);
    });
    walk([&](int mesh, const glm::dmat4& world) { add_mesh(mesh, world); });
    if (!any_colors_) soup_.colors.clear();
    if (!all_normals_) soup_.normals.clear();
    return std::move(soup_);
  }

 private:
  struct MeshSize {
    uint64_t vertices = 0;
    uint64_t triangles = 0;
  };

  [[noreturn]] void fail(const std::string& reason) const { throw InputError(file_, reason); }

  // The default scene's nodes, else scene 0's, else every node that is no other node's child.
  std::vector<int> root_nodes() const {
    if (!model_.scenes.empty()) {
      const int scene = model_.defaultScene >= 0 && size_t(model_.defaultScene) < model_.scenes.size()
                            ? model_.defaultScene
                            : 0;
      return model_.scenes[size_t(scene)].nodes;
    }
    std::vector<bool> is_child(model_.nodes.size(), false);
    for (const tinygltf::Node& node : model_.nodes)
      for (int child : node.children)
        if (child >= 0 && size_t(child) < is_child.size()) is_child[size_t(child)] = true;
    std::vector<int> roots;
    for (size_t i = 0; i < is_child.size(); ++i)
      if (!is_child[i]) roots.push_back(int(i));
    return roots;
  }

  static bool surface_mode(int mode) {
    return mode == TINYGLTF_MODE_TRIANGLES || mode == TINYGLTF_MODE_TRIANGLE_STRIP ||
           mode == TINYGLTF_MODE_TRIANGLE_FAN;
  }

  static glm::dmat4 local_transform(const tinygltf::Node& node) {
    if (node.matrix.size() == 16) return glm::make_mat4(node.matrix.data());  // column-major, as glTF
    glm::dmat4 m(1.0);
    if (node.translation.size() == 3)
      m = glm::translate(m, glm::dvec3(node.translation[0], node.translation[1], node.translation[2]));
    if (node.rotation.size() == 4)  // glTF quaternions are (x, y, z, w); glm's constructor takes w first
      m *= glm::mat4_cast(
          glm::normalize(glm::dquat(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2])));
    if (node.scale.size() == 3) m = glm::scale(m, glm::dvec3(node.scale[0], node.scale[1], node.scale[2]));
    return m;
  }

  // How many node instances walk() would enter (a node under k parent instances counts k times), found
  // without walking them: the counts flow from the roots down the hierarchy in topological order, each
  // sum capped just past kMaxNodeInstances, in O(nodes + children). Nodes on a cycle are left out (walk()
  // reports the cycle); missing children are skipped (walk() reports them).
  uint64_t node_instances() const {
    const size_t n = model_.nodes.size();
    constexpr uint64_t cap = uint64_t(kMaxNodeInstances) + 1;
    const auto add = [&](uint64_t a, uint64_t b) { return std::min(cap, a + b); };
    const auto valid = [&](int index) { return index >= 0 && size_t(index) < n; };
    std::vector<uint64_t> count(n, 0);
    std::vector<uint32_t> parents(n, 0);
    for (const tinygltf::Node& node : model_.nodes)
      for (const int child : node.children)
        if (valid(child)) ++parents[size_t(child)];
    for (const int root : root_nodes())
      if (valid(root)) count[size_t(root)] = add(count[size_t(root)], 1);
    std::vector<size_t> ready;
    for (size_t v = 0; v < n; ++v)
      if (parents[v] == 0) ready.push_back(v);
    uint64_t total = 0;
    while (!ready.empty()) {
      const size_t v = ready.back();
      ready.pop_back();
      total = add(total, count[v]);
      for (const int child : model_.nodes[v].children) {
        if (!valid(child)) continue;
        count[size_t(child)] = add(count[size_t(child)], count[v]);
        if (--parents[size_t(child)] == 0) ready.push_back(size_t(child));
      }
    }
    return total;
  }

  // Calls `instance(mesh, world)` for every mesh instance of the scene, in depth-first order (a node's
  // mesh before its children's). Iterative, so a deep hierarchy cannot overflow the stack; a node met
  // again below itself is a cycle; nodes shared by several parents are walked once per path, at most
  // kMaxNodeInstances node instances in all.
  template <class Instance>
  void walk(Instance instance) const {
    if (model_.nodes.empty() && model_.scenes.empty()) {
      for (size_t m = 0; m < model_.meshes.size(); ++m) instance(int(m), glm::dmat4(1.0));  // a bare library
      return;
    }
    struct Frame {
      int node;
      glm::dmat4 world;
      size_t next_child = 0;
    };
    std::vector<Frame> path;
    std::vector<bool> on_path(model_.nodes.size(), false);
    size_t visited = 0;
    const auto enter = [&](int index, const glm::dmat4& parent) {
      if (index < 0 || size_t(index) >= model_.nodes.size())
        fail("scene refers to missing node " + std::to_string(index));
      if (on_path[size_t(index)]) fail("the node hierarchy has a cycle");
      if (++visited > kMaxNodeInstances)
        fail("the scene has more than " + std::to_string(kMaxNodeInstances) +
             " node instances (nodes shared by many parents multiply)");
      const tinygltf::Node& node = model_.nodes[size_t(index)];
      path.push_back({index, parent * local_transform(node)});
      on_path[size_t(index)] = true;
      if (node.mesh >= 0) instance(node.mesh, path.back().world);
    };
    for (int root : root_nodes()) {
      enter(root, glm::dmat4(1.0));
      while (!path.empty()) {
        Frame& top = path.back();
        const std::vector<int>& children = model_.nodes[size_t(top.node)].children;
        if (top.next_child < children.size()) {
          const glm::dmat4 world = top.world;  // enter() may reallocate the path
          enter(children[top.next_child++], world);
        } else {
          on_path[size_t(top.node)] = false;
          path.pop_back();
        }
      }
    }
  }

  // Vertices and triangles one instance of the mesh adds, from its accessors' counts (checked against
  // their buffer views, so no count here is larger than the file can back).
  MeshSize mesh_size(int mesh_index) const {
    if (mesh_index < 0 || size_t(mesh_index) >= model_.meshes.size())
      fail("node refers to missing mesh " + std::to_string(mesh_index));
    MeshSize size;
    for (const tinygltf::Primitive& primitive : model_.meshes[size_t(mesh_index)].primitives) {
      const int mode = primitive.mode < 0 ? TINYGLTF_MODE_TRIANGLES : primitive.mode;
      const auto position = primitive.attributes.find("POSITION");
      if (!surface_mode(mode) || position == primitive.attributes.end())
        continue;  // skipped or reported later
      const size_t vertices = checked_count(position->second, "POSITION");
      const size_t corners = primitive.indices >= 0 ? checked_count(primitive.indices, "indices") : vertices;
      size.vertices += vertices;
      size.triangles += mode == TINYGLTF_MODE_TRIANGLES ? corners / 3 : (corners > 2 ? corners - 2 : 0);
    }
    return size;
  }

  // The accessor's element count after checking its layout (view bounds, or the ceiling when it has no
  // buffer view and is all zeros plus sparse values).
  size_t checked_count(int index, const char* what) const {
    if (index < 0 || size_t(index) >= model_.accessors.size())
      fail(std::string(what) + " refers to missing accessor " + std::to_string(index));
    const tinygltf::Accessor& accessor = model_.accessors[size_t(index)];
    const size_t element_size =
        component_size(accessor.componentType) * size_t(component_count(accessor.type));
    if (element_size == 0) fail(std::string(what) + " accessor has an unknown type or component type");
    if (accessor.bufferView >= 0)
      view_bytes(accessor.bufferView, accessor.byteOffset, accessor.count, element_size, what);
    else
      check_limit(accessor.count, 3 * uint64_t(kMaxTriangles), std::string(what) + " accessor count", file_);
    return accessor.count;
  }

  void add_mesh(int mesh_index, const glm::dmat4& world) {
    if (size_t(mesh_index) >= model_.meshes.size())
      fail("node refers to missing mesh " + std::to_string(mesh_index));
    const uint32_t object = next_object_++;
    const tinygltf::Mesh& mesh = model_.meshes[size_t(mesh_index)];
    for (size_t p = 0; p < mesh.primitives.size(); ++p)
      add_primitive(mesh.primitives[p], world, object,
                    "mesh " + std::to_string(mesh_index) + " primitive " + std::to_string(p));
  }

  void add_primitive(const tinygltf::Primitive& primitive, const glm::dmat4& world, uint32_t object,
                     const std::string& what) {
    const int mode = primitive.mode < 0 ? TINYGLTF_MODE_TRIANGLES : primitive.mode;
    if (!surface_mode(mode)) return;  // points and lines have no surface
    const auto attribute = [&](const char* name) {
      const auto it = primitive.attributes.find(name);
      return it == primitive.attributes.end() ? -1 : it->second;
    };
    if (attribute("POSITION") < 0) fail(what + " has no POSITION attribute");
    const std::vector<double> positions =
        read_accessor(attribute("POSITION"), {3}, false, what + " POSITION");
    const size_t count = positions.size() / 3;
    const size_t base = soup_.positions.size();
    const glm::dmat3 normal_matrix = glm::inverseTranspose(glm::dmat3(world));
    for (size_t i = 0; i < count; ++i)
      soup_.positions.push_back(
          glm::vec3(world * glm::dvec4(positions[3 * i], positions[3 * i + 1], positions[3 * i + 2], 1.0)));

    if (attribute("NORMAL") >= 0) {
      if (checked_count(attribute("NORMAL"), "NORMAL") != count)
        fail(what + ": NORMAL and POSITION counts differ");
      const std::vector<double> normals = read_accessor(attribute("NORMAL"), {3}, false, what + " NORMAL");
      if (normals.size() != positions.size()) fail(what + ": NORMAL and POSITION counts differ");
      soup_.normals.resize(base);
      for (size_t i = 0; i < count; ++i) {
        const glm::dvec3 n =
            normal_matrix * glm::dvec3(normals[3 * i], normals[3 * i + 1], normals[3 * i + 2]);
        soup_.normals.push_back(glm::vec3(glm::length(n) > 0.0 ? glm::normalize(n) : n));
      }
    } else {
      all_normals_ = false;
    }

    soup_.colors.resize(base, glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));
    if (attribute("COLOR_0") >= 0) {
      const int accessor = attribute("COLOR_0");
      if (checked_count(accessor, "COLOR_0") != count) fail(what + ": COLOR_0 and POSITION counts differ");
      const std::vector<double> colors = read_accessor(accessor, {3, 4}, true, what + " COLOR_0");
      const size_t components = size_t(component_count(model_.accessors[size_t(accessor)].type));
      if (colors.size() != count * components) fail(what + ": COLOR_0 and POSITION counts differ");
      for (size_t i = 0; i < count; ++i) {
        const double* c = &colors[components * i];
        soup_.colors.emplace_back(c[0], c[1], c[2], components == 4 ? c[3] : 1.0);
      }
      any_colors_ = true;
    } else {
      soup_.colors.resize(base + count, glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));
    }

    std::vector<uint64_t> indices;
    if (primitive.indices >= 0) {
      for (double value : read_accessor(primitive.indices, {1}, false, what + " indices")) {
        if (!(value >= 0.0) || value >= double(count))
          fail(what + ": index " + std::to_string(int64_t(value)) + " is out of range (" +
               std::to_string(count) + " vertices)");
        indices.push_back(uint64_t(value));
      }
    } else {
      for (size_t i = 0; i < count; ++i) indices.push_back(i);
    }

    const GltfPrimitiveAppearance appearance(
        primitive, count, texcoord_sets_,
        [this](int accessor, const std::string& name) { return read_accessor(accessor, {2}, false, name); }, file_,
        what);
    const bool mirrored = glm::determinant(glm::dmat3(world)) < 0.0;  // a mirroring transform flips winding
    const auto add = [&](uint64_t a, uint64_t b, uint64_t c) {
      if (mirrored) std::swap(b, c);
      soup_.add_face({int64_t(base + a), int64_t(base + b), int64_t(base + c)});
      soup_.face_objects.push_back(object);
      appearance.add_face(&soup_, a, b, c);
    };
    const size_t n = indices.size();
    if (mode == TINYGLTF_MODE_TRIANGLES) {
      for (size_t i = 0; i + 2 < n; i += 3) add(indices[i], indices[i + 1], indices[i + 2]);
    } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
      for (size_t i = 0; i + 2 < n; ++i)
        i % 2 == 0 ? add(indices[i], indices[i + 1], indices[i + 2])
                   : add(indices[i + 1], indices[i], indices[i + 2]);
    } else {
      for (size_t i = 1; i + 1 < n; ++i) add(indices[i], indices[i + 1], indices[0]);
    }
  }

  // The accessor's values, component after component, as doubles. @p components lists the allowed
  // component counts; integer colours are always read as normalised (the specification requires it).
  std::vector<double> read_accessor(int index, std::initializer_list<int> components, bool force_normalized,
                                    const std::string& what) const {
    if (index < 0 || size_t(index) >= model_.accessors.size())
      fail(what + " refers to missing accessor " + std::to_string(index));
    const tinygltf::Accessor& accessor = model_.accessors[size_t(index)];
    const int width = component_count(accessor.type);
    if (std::find(components.begin(), components.end(), width) == components.end())
      fail(what + " has the wrong accessor type");
    const size_t element_size = component_size(accessor.componentType) * size_t(width);
    if (element_size == 0) fail(what + " has an unknown component type");
    const bool normalized =
        accessor.normalized || (force_normalized && accessor.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT);
    checked_count(index, what.c_str());  // bounds the allocation below
    std::vector<double> values(accessor.count * size_t(width), 0.0);
    if (accessor.bufferView >= 0) {
      const auto [data, stride] =
          view_bytes(accessor.bufferView, accessor.byteOffset, accessor.count, element_size, what);
      for (size_t i = 0; i < accessor.count; ++i)
        for (int k = 0; k < width; ++k)
          values[i * size_t(width) + size_t(k)] =
              decode(data + i * stride + size_t(k) * component_size(accessor.componentType),
                     accessor.componentType, normalized);
    }
    if (accessor.sparse.isSparse) apply_sparse(accessor, width, normalized, &values, what);
    return values;
  }

  void apply_sparse(const tinygltf::Accessor& accessor, int width, bool normalized,
                    std::vector<double>* values, const std::string& what) const {
    const auto& sparse = accessor.sparse;
    if (sparse.count < 0 || size_t(sparse.count) > accessor.count)
      fail(what + ": sparse count " + std::to_string(sparse.count) + " is outside 0.." +
           std::to_string(accessor.count));
    if (sparse.indices.byteOffset < 0 || sparse.values.byteOffset < 0)
      fail(what + ": negative sparse byteOffset");
    const size_t count = size_t(sparse.count);
    const size_t index_size = component_size(sparse.indices.componentType);
    const size_t value_size = component_size(accessor.componentType);
    if (index_size == 0) fail(what + ": bad sparse index type");
    const auto [index_data, index_stride] =
        view_bytes(sparse.indices.bufferView, size_t(sparse.indices.byteOffset), count, index_size, what);
    const auto [value_data, value_stride] = view_bytes(
        sparse.values.bufferView, size_t(sparse.values.byteOffset), count, value_size * size_t(width), what);
    for (size_t i = 0; i < count; ++i) {
      const double target = decode(index_data + i * index_stride, sparse.indices.componentType, false);
      if (!(target >= 0.0) || target >= double(accessor.count)) fail(what + ": sparse index out of range");
      for (int k = 0; k < width; ++k)
        (*values)[size_t(target) * size_t(width) + size_t(k)] = decode(
            value_data + i * value_stride + size_t(k) * value_size, accessor.componentType, normalized);
    }
  }

  // The bytes of `count` elements of `element_size` bytes in a buffer view, checked against its buffer.
  std::pair<const uint8_t*, size_t> view_bytes(int view_index, size_t offset, size_t count,
                                               size_t element_size, const std::string& what) const {
    if (view_index < 0 || size_t(view_index) >= model_.bufferViews.size())
      fail(what + " refers to a missing buffer view");
    const tinygltf::BufferView& view = model_.bufferViews[size_t(view_index)];
    if (view.buffer < 0 || size_t(view.buffer) >= model_.buffers.size())
      fail(what + " refers to a missing buffer");
    const std::vector<unsigned char>& buffer = model_.buffers[size_t(view.buffer)].data;
    const size_t stride = view.byteStride > 0 ? view.byteStride : element_size;
    if (stride < element_size) fail(what + ": byte stride smaller than an element");
    if (view.byteOffset > buffer.size() || view.byteLength > buffer.size() - view.byteOffset)
      fail(what + ": buffer view runs past the end of its buffer (truncated file?)");
    // Every step stays below view.byteLength, so no sum or product here can wrap (an offset of
    // 2^64 - 8 or a count of 2^61 is just too large).
    if (count > 0 && (offset > view.byteLength || element_size > view.byteLength - offset ||
                      count - 1 > (view.byteLength - offset - element_size) / stride))
      fail(what + ": accessor runs past the end of its buffer view (truncated file?)");
    return {buffer.data() + view.byteOffset + offset, stride};
  }

  const tinygltf::Model& model_;
  const std::string& file_;
  PolygonSoup soup_;
  int texcoord_sets_ = 0;
  uint32_t next_object_ = 0;
  bool any_colors_ = false;
  bool all_normals_ = true;
};

}  // namespace

PolygonSoup read_gltf(const std::vector<uint8_t>& bytes, const std::string& path, bool binary) {
  if (bytes.size() > std::numeric_limits<unsigned int>::max())
    throw InputError(path, "file too large for the glTF reader");
  // tinygltf parses only what these checks passed: a sound GLB container, shallow JSON, integer fields
  // in range and resource URIs inside the model's folder.
  const std::string_view json =
      binary ? glb_json_chunk(bytes, path)
             : std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  check_json_depth(json, path);
  check_gltf_json(json, path);

  tinygltf::TinyGLTF loader;
  GltfImages images(std::filesystem::path(path).parent_path());
  images.attach(&loader);
  ResourceFolder folder{std::filesystem::path(path).parent_path(), path, {}};
  loader.SetFsCallbacks({&resource_exists, &unexpanded_path, &read_resource, &refuse_write, &folder});
  tinygltf::Model model;
  std::string error, warning;
  const std::string base_dir = folder.path.string();
  const bool ok = binary ? loader.LoadBinaryFromMemory(&model, &error, &warning, bytes.data(),
                                                       unsigned(bytes.size()), base_dir)
                         : loader.LoadASCIIFromString(&model, &error, &warning,
                                                      reinterpret_cast<const char*>(bytes.data()),
                                                      unsigned(bytes.size()), base_dir);
  // A refused buffer fails the load; a refused image does not (its material keeps its factor, with a
  // warning from the materials).
  if (!ok && !folder.refusal.empty()) throw InputError(path, folder.refusal);
  if (!ok)
    throw InputError(path, std::string(binary ? "invalid GLB" : "invalid glTF") +
                               (error.empty() ? std::string() : ": " + one_line(error)));
  // Compressed geometry would read as empty buffers; say so instead of reporting degenerate faces.
  for (const std::string& extension : model.extensionsRequired)
    if (extension == "KHR_draco_mesh_compression" || extension == "EXT_meshopt_compression")
      throw InputError(path, "requires the unsupported glTF extension " + printable_excerpt(extension));
  PolygonSoup soup = GltfReader(model, path, images).read();
  warning = GltfImages::without_image_warnings(warning);
  if (!warning.empty()) soup.warnings.push_back(printable(one_line(warning)));
  return soup;
}

}  // namespace relievo
