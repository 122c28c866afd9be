#include "canvas/normal_map.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>

#include "core/parallel.h"
#include "mesh/texture.h"

namespace relievo {

namespace {

constexpr int kBandRows = 16;

// A material's normal map as a sampler of its own (the map's texture coordinates, transform and wrap).
struct MapLook {
  std::unique_ptr<TextureSampler> sampler;
  int texcoord = 0;
  float scale = 1.0f;
};

bool usable(const Mesh& mesh, const NormalMap& map) {
  return map.texture >= 0 && size_t(map.texture) < mesh.textures.size() &&
         !mesh.textures[size_t(map.texture)].image.empty() && size_t(map.texcoord) < mesh.corner_texcoords.size() &&
         mesh.corner_texcoords[size_t(map.texcoord)].size() == mesh.triangles.size();
}

std::vector<MapLook> map_looks(const Mesh& mesh) {
  std::vector<MapLook> looks(mesh.materials.size());
  for (size_t m = 0; m < mesh.materials.size(); ++m) {
    const NormalMap& map = mesh.materials[m].normal_map;
    if (!usable(mesh, map)) continue;
    MeshMaterial reader;
    reader.texcoord = map.texcoord;
    reader.transform = map.transform;
    reader.wrap_s = map.wrap_s;
    reader.wrap_t = map.wrap_t;
    looks[m].sampler = std::make_unique<TextureSampler>(mesh.textures[size_t(map.texture)], reader);
    looks[m].texcoord = map.texcoord;
    looks[m].scale = map.scale;
  }
  return looks;
}

// What a face's pixels share: the inverse of the matrix of its clip-space (x, y, w) columns (the
// perspective-correct weights are M⁻¹ (ndc x, ndc y, 1), normalised), its texture coordinates and its
// view-space tangent T (∂p/∂u) and up U (−∂p/∂v).
struct FaceFrame {
  glm::mat3 inverse{1.0f};
  std::array<glm::vec2, 3> uv{};
  glm::vec3 tangent{0.0f}, up{0.0f};
};

std::optional<FaceFrame> face_frame(const Mesh& mesh, const glm::mat4& view, const std::vector<glm::vec4>& clip,
                                    const MapLook& look, size_t f) {
  const glm::uvec3 t = mesh.triangles[f];
  const glm::vec4 &a = clip[t.x], &b = clip[t.y], &c = clip[t.z];
  const glm::mat3 matrix(a.x, a.y, a.w, b.x, b.y, b.w, c.x, c.y, c.w);
  const float det = glm::determinant(matrix);
  const float size = std::max({std::abs(a.w), std::abs(b.w), std::abs(c.w), 1e-30f});
  if (!(std::abs(det) > 1e-12f * size * size * size)) return std::nullopt;  // edge-on
  FaceFrame frame;
  frame.inverse = glm::inverse(matrix);
  frame.uv = mesh.corner_texcoords[size_t(look.texcoord)][f];
  const glm::vec3 p0(view * glm::vec4(mesh.positions[t.x], 1.0f)), p1(view * glm::vec4(mesh.positions[t.y], 1.0f)),
      p2(view * glm::vec4(mesh.positions[t.z], 1.0f));
  const glm::vec3 e1 = p1 - p0, e2 = p2 - p0;
  const glm::vec2 d1 = frame.uv[1] - frame.uv[0], d2 = frame.uv[2] - frame.uv[0];
  const float uv_det = d1.x * d2.y - d2.x * d1.y;
  if (!(std::abs(uv_det) > 1e-20f)) return std::nullopt;  // no uv area: no tangent frame
  frame.tangent = (e1 * d2.y - e2 * d1.y) / uv_det;
  frame.up = -(e2 * d1.x - e1 * d2.x) / uv_det;
  return frame;
}

glm::vec2 uv_at(const FaceFrame& frame, float ndc_x, float ndc_y) {
  glm::vec3 w = frame.inverse * glm::vec3(ndc_x, ndc_y, 1.0f);
  const float sum = w.x + w.y + w.z;
  w = std::abs(sum) > 1e-30f ? w / sum : glm::vec3(1.0f / 3.0f);
  return w.x * frame.uv[0] + w.y * frame.uv[1] + w.z * frame.uv[2];
}

// The normal n bent by tangent-space normal t (already unpacked and scaled).
glm::vec3 bend(glm::vec3 n, const FaceFrame& frame, glm::vec3 t) {
  glm::vec3 tangent = frame.tangent - n * glm::dot(n, frame.tangent);
  const float tl = glm::length(tangent);
  if (!(tl > 1e-20f)) return n;
  tangent /= tl;
  glm::vec3 up = frame.up - n * glm::dot(n, frame.up) - tangent * glm::dot(tangent, frame.up);
  const float ul = glm::length(up);
  up = ul > 1e-20f ? up / ul : glm::cross(n, tangent);
  const glm::vec3 bent = tangent * t.x + up * t.y + n * t.z;
  const float length = glm::length(bent);
  return length > 1e-6f ? bent / length : n;
}

}  // namespace

bool has_normal_maps(const Mesh& mesh) {
  if (mesh.face_materials.empty()) return false;
  return std::any_of(mesh.materials.begin(), mesh.materials.end(),
                     [&](const MeshMaterial& m) { return usable(mesh, m.normal_map); });
}

void apply_normal_maps(const Mesh& mesh, const glm::mat4& view, const std::vector<glm::vec4>& clip,
                       const Image<int32_t>& face_id, Image<glm::vec3>* normal) {
  const std::vector<MapLook> looks = map_looks(mesh);
  const int w = face_id.width, h = face_id.height;
  const float step_x = 2.0f / float(w), step_y = -2.0f / float(h);
  parallel_for(size_t((h + kBandRows - 1) / kBandRows), 0, [&](size_t band) {
    int32_t cached = -1;
    std::optional<FaceFrame> frame;
    const MapLook* look = nullptr;
    const int y_end = std::min(h, int(band + 1) * kBandRows);
    for (int y = int(band) * kBandRows; y < y_end; ++y) {
      const float ndc_y = 1.0f - (float(y) + 0.5f) * (2.0f / float(h));
      for (int x = 0; x < w; ++x) {
        const int32_t f = face_id(x, y);
        if (f < 0) continue;
        if (f != cached) {
          cached = f;
          frame.reset();
          look = nullptr;
          const int32_t m = mesh.face_materials[size_t(f)];
          if (m >= 0 && size_t(m) < looks.size() && looks[size_t(m)].sampler) {
            look = &looks[size_t(m)];
            frame = face_frame(mesh, view, clip, *look, size_t(f));
          }
        }
        if (!frame) continue;
        const float ndc_x = (float(x) + 0.5f) * (2.0f / float(w)) - 1.0f;
        const glm::vec2 uv = uv_at(*frame, ndc_x, ndc_y);
        const glm::vec2 du = uv_at(*frame, ndc_x + step_x, ndc_y) - uv, dv = uv_at(*frame, ndc_x, ndc_y + step_y) - uv;
        const glm::vec4 texel = look->sampler->sample(uv, du, dv);
        glm::vec3 t = 2.0f * glm::vec3(texel) - 1.0f;
        t.x *= look->scale;
        t.y *= look->scale;
        glm::vec3& n = (*normal)(x, y);
        n = bend(n, *frame, t);
      }
    }
  });
}

}  // namespace relievo
