#include "canvas/appearance.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "core/parallel.h"
#include "mesh/texture.h"

namespace relievo {

namespace {

constexpr int kBandRows = 16;  // rows per work item: large enough to amortise, small enough to balance

// What the pixels of one face share: its material's factor and sampler, the inverse of the matrix whose
// columns are its clip-space (x, y, w), and its corner texture coordinates.
struct FaceState {
  glm::vec3 factor{1.0f};
  const TextureSampler* sampler = nullptr;
  glm::mat3 inverse{1.0f};
  std::array<glm::vec2, 3> uv{};
};

}  // namespace

bool has_appearance(const Mesh& mesh) {
  if (mesh.materials.empty() || mesh.face_materials.size() != mesh.triangles.size()) return false;
  return std::any_of(mesh.face_materials.begin(), mesh.face_materials.end(),
                     [&](int32_t m) { return m >= 0 && size_t(m) < mesh.materials.size(); });
}

void resolve_appearance(const Mesh& mesh, const std::vector<glm::vec4>& clip, const Image<int32_t>& face_id,
                        const AppearanceParams& params, Image<glm::vec3>* albedo) {
  if (!has_appearance(mesh)) return;
  std::vector<std::unique_ptr<TextureSampler>> samplers(mesh.materials.size());
  if (params.textures)
    for (size_t m = 0; m < mesh.materials.size(); ++m) {
      const MeshMaterial& material = mesh.materials[m];
      if (material.texture >= 0 && size_t(material.texture) < mesh.textures.size() &&
          size_t(material.texcoord) < mesh.corner_texcoords.size() &&
          !mesh.textures[size_t(material.texture)].image.empty())
        samplers[m] = std::make_unique<TextureSampler>(mesh.textures[size_t(material.texture)], material);
    }

  const int w = albedo->width, h = albedo->height;
  // d(ndc)/d(pixel): x grows right, ndc y grows up while pixel rows grow down.
  const float step_x = 2.0f / float(w), step_y = -2.0f / float(h);
  const auto face_state = [&](int32_t f, FaceState* state) {
    const MeshMaterial& material = *mesh.material_of(size_t(f));
    state->factor = glm::clamp(glm::vec3(material.base_color), 0.0f, 1.0f);
    state->sampler = samplers[size_t(mesh.face_materials[size_t(f)])].get();
    if (!state->sampler) return;
    const glm::uvec3 t = mesh.triangles[size_t(f)];
    const glm::vec4 &a = clip[t.x], &b = clip[t.y], &c = clip[t.z];
    const glm::mat3 m(a.x, a.y, a.w, b.x, b.y, b.w, c.x, c.y, c.w);
    const float det = glm::determinant(m);
    const float scale = std::max({std::abs(a.w), std::abs(b.w), std::abs(c.w), 1e-30f});
    if (!(std::abs(det) > 1e-12f * scale * scale * scale)) {  // the plane passes through the eye
      state->sampler = nullptr;
      return;
    }
    state->inverse = glm::inverse(m);
    state->uv = mesh.corner_texcoords[size_t(mesh.materials[size_t(mesh.face_materials[size_t(f)])].texcoord)]
                                     [size_t(f)];
  };

  const size_t bands = size_t((h + kBandRows - 1) / kBandRows);
  parallel_for(bands, params.threads, [&](size_t band) {
    FaceState state;
    int32_t current = -1;
    const int y_end = std::min(h, int(band + 1) * kBandRows);
    for (int y = int(band) * kBandRows; y < y_end; ++y) {
      const float ndc_y = 1.0f - 2.0f * (float(y) + 0.5f) / float(h);
      const int32_t* faces = &face_id.pixels[face_id.index(0, y)];
      glm::vec3* out = &albedo->pixels[albedo->index(0, y)];
      for (int x = 0; x < w; ++x) {
        const int32_t f = faces[x];
        if (f < 0 || !mesh.material_of(size_t(f))) continue;
        if (f != current) {
          face_state(f, &state);
          current = f;
        }
        if (!state.sampler) {
          if (params.factors) out[x] = state.factor;
          continue;
        }
        // Perspective-correct weights: the pixel's (ndc x, ndc y, 1) is M β / w, so β ∝ M⁻¹ (x, y, 1).
        const glm::vec3 g = state.inverse * glm::vec3(2.0f * (float(x) + 0.5f) / float(w) - 1.0f, ndc_y, 1.0f);
        const float sum = g.x + g.y + g.z;
        if (!(std::abs(sum) > 1e-30f)) {
          out[x] = state.factor;
          continue;
        }
        const float inv_sum = 1.0f / sum;
        const glm::vec3 beta = g * inv_sum;
        const glm::vec3 gx = state.inverse[0] * step_x, gy = state.inverse[1] * step_y;
        const glm::vec3 dbeta_dx = (gx - beta * (gx.x + gx.y + gx.z)) * inv_sum;
        const glm::vec3 dbeta_dy = (gy - beta * (gy.x + gy.y + gy.z)) * inv_sum;
        const std::array<glm::vec2, 3>& uv = state.uv;
        const glm::vec2 p = beta.x * uv[0] + beta.y * uv[1] + beta.z * uv[2];
        const glm::vec2 dx = dbeta_dx.x * uv[0] + dbeta_dx.y * uv[1] + dbeta_dx.z * uv[2];
        const glm::vec2 dy = dbeta_dy.x * uv[0] + dbeta_dy.y * uv[1] + dbeta_dy.z * uv[2];
        out[x] = glm::clamp(state.factor * glm::vec3(state.sampler->sample(p, dx, dy)), 0.0f, 1.0f);
      }
    }
  });
}

}  // namespace relievo
