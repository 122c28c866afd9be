#include "canvas/appearance.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <vector>

#include "core/float4.h"
#include "core/parallel.h"
#include "mesh/texture.h"

namespace relievo {

namespace {

namespace stdx = std::experimental;
constexpr int kBandRows = 16;  // rows per work item: large enough to amortise, small enough to balance
constexpr size_t kLanes = 4;   // pixels interpolated at once (Float4 lanes)
constexpr size_t kCachedFaces = 256;  // face states kept per work item, by face index modulo this

// What a material gives its pixels: its colour factor and, when it shows a texture, the sampler.
struct MaterialLook {
  glm::vec3 factor{1.0f};
  std::unique_ptr<TextureSampler> sampler;
  int texcoord = 0;
};

// What the pixels of one face share: its material (-1 = none), the inverse of the matrix whose columns
// are its clip-space (x, y, w), that inverse's changes per pixel step right and down with their sums,
// and its corner texture coordinates. `textured` is false where the face shows its factor instead.
struct FaceState {
  int32_t face = -1;
  int32_t material = -1;
  bool textured = false;
  glm::mat3 inverse{1.0f};
  glm::vec3 gx{0.0f}, gy{0.0f};
  float gx_sum = 0.0f, gy_sum = 0.0f;
  std::array<glm::vec2, 3> uv{};
};

// The textured pixels of one row, gathered for the sampler: their columns and materials, their texture
// coordinates and per-pixel changes (one array per component, the layout TexcoordSpan reads), and the
// sampled colours. Arrays hold the row's width plus one group of lanes, so whole groups can be stored.
struct RowSamples {
  size_t count = 0;
  std::vector<int> column;
  std::vector<int32_t> material;
  std::vector<float> u, v, du_dx, dv_dx, du_dy, dv_dy;
  std::vector<glm::vec4> color;
  explicit RowSamples(int width)
      : column(size_t(width) + kLanes),
        material(size_t(width) + kLanes),
        u(column.size()),
        v(column.size()),
        du_dx(column.size()),
        dv_dx(column.size()),
        du_dy(column.size()),
        dv_dy(column.size()),
        color(column.size()) {}
  TexcoordSpan span(size_t first, size_t n) const {
    return {n, &u[first], &v[first], &du_dx[first], &dv_dx[first], &du_dy[first], &dv_dy[first]};
  }
};

std::vector<MaterialLook> material_looks(const Mesh& mesh, bool textures) {
  std::vector<MaterialLook> looks(mesh.materials.size());
  for (size_t m = 0; m < mesh.materials.size(); ++m) {
    const MeshMaterial& material = mesh.materials[m];
    looks[m].factor = glm::clamp(glm::vec3(material.base_color), 0.0f, 1.0f);
    looks[m].texcoord = material.texcoord;
    if (textures && material.texture >= 0 && size_t(material.texture) < mesh.textures.size() &&
        size_t(material.texcoord) < mesh.corner_texcoords.size() &&
        !mesh.textures[size_t(material.texture)].image.empty())
      looks[m].sampler = std::make_unique<TextureSampler>(mesh.textures[size_t(material.texture)], material);
  }
  return looks;
}

FaceState face_state(const Mesh& mesh, const std::vector<glm::vec4>& clip,
                     const std::vector<MaterialLook>& looks, int32_t f, glm::vec2 step) {
  FaceState state;
  state.face = f;
  const int32_t m = mesh.material_of(size_t(f)) ? mesh.face_materials[size_t(f)] : -1;
  state.material = m;
  if (m < 0 || !looks[size_t(m)].sampler) return state;
  const glm::uvec3 t = mesh.triangles[size_t(f)];
  const glm::vec4 &a = clip[t.x], &b = clip[t.y], &c = clip[t.z];
  const glm::mat3 matrix(a.x, a.y, a.w, b.x, b.y, b.w, c.x, c.y, c.w);
  const float det = glm::determinant(matrix);
  const float scale = std::max({std::abs(a.w), std::abs(b.w), std::abs(c.w), 1e-30f});
  if (!(std::abs(det) > 1e-12f * scale * scale * scale)) return state;  // the plane passes through the eye
  state.textured = true;
  state.inverse = glm::inverse(matrix);
  state.gx = state.inverse[0] * step.x;
  state.gy = state.inverse[1] * step.y;
  state.gx_sum = state.gx.x + state.gx.y + state.gx.z;
  state.gy_sum = state.gy.x + state.gy.y + state.gy.z;
  state.uv = mesh.corner_texcoords[size_t(looks[size_t(m)].texcoord)][size_t(f)];
  return state;
}

// Texture coordinates and their per-pixel changes at the pixels [x, end) of one row (at ndc_y), all on one
// face, appended to `samples` four pixels at a time, one pixel per lane (so a pixel's values do not depend
// on the run it falls in): perspective-correct weights β ∝ M⁻¹ (ndc x, ndc y, 1) (the pixel's (x, y, 1) is
// M β / w), their derivatives, and the weighted corner coordinates. Pixels whose weights do not normalise
// get the factor.
void interpolate_run(const FaceState& s, int x, int end, const float* ndc_xs, float ndc_y, glm::vec3 factor,
                     RowSamples* samples, glm::vec3* out) {
  const glm::mat3& m = s.inverse;
  const std::array<glm::vec2, 3>& uv = s.uv;
  for (; x < end; x += int(kLanes)) {
    const size_t n = std::min(kLanes, size_t(end - x));
    const Float4 ndc_x(ndc_xs + x, stdx::element_aligned);
    const Float4 g0 = m[0][0] * ndc_x + m[1][0] * ndc_y + m[2][0] * 1.0f;
    const Float4 g1 = m[0][1] * ndc_x + m[1][1] * ndc_y + m[2][1] * 1.0f;
    const Float4 g2 = m[0][2] * ndc_x + m[1][2] * ndc_y + m[2][2] * 1.0f;
    const Float4 sum = g0 + g1 + g2;
    const Float4::mask_type valid = stdx::abs(sum) > 1e-30f;
    const Float4 inv_sum = 1.0f / sum;
    const Float4 b0 = g0 * inv_sum, b1 = g1 * inv_sum, b2 = g2 * inv_sum;
    const Float4 bx0 = (s.gx.x - b0 * s.gx_sum) * inv_sum, bx1 = (s.gx.y - b1 * s.gx_sum) * inv_sum,
                 bx2 = (s.gx.z - b2 * s.gx_sum) * inv_sum;
    const Float4 by0 = (s.gy.x - b0 * s.gy_sum) * inv_sum, by1 = (s.gy.y - b1 * s.gy_sum) * inv_sum,
                 by2 = (s.gy.z - b2 * s.gy_sum) * inv_sum;
    const Float4 lanes[6] = {
        b0 * uv[0].x + b1 * uv[1].x + b2 * uv[2].x,    b0 * uv[0].y + b1 * uv[1].y + b2 * uv[2].y,
        bx0 * uv[0].x + bx1 * uv[1].x + bx2 * uv[2].x, bx0 * uv[0].y + bx1 * uv[1].y + bx2 * uv[2].y,
        by0 * uv[0].x + by1 * uv[1].x + by2 * uv[2].x, by0 * uv[0].y + by1 * uv[1].y + by2 * uv[2].y};
    float* const arrays[6] = {samples->u.data(),     samples->v.data(),     samples->du_dx.data(),
                              samples->dv_dx.data(), samples->du_dy.data(), samples->dv_dy.data()};
    const size_t at = samples->count;
    if (all_of(valid)) {  // store whole groups; lanes past `end` are overwritten by the next run
      for (size_t c = 0; c < 6; ++c) lanes[c].copy_to(arrays[c] + at, stdx::element_aligned);
      for (size_t k = 0; k < n; ++k) samples->column[at + k] = x + int(k);
      std::fill_n(&samples->material[at], n, s.material);
      samples->count += n;
      continue;
    }
    for (size_t k = 0; k < n; ++k) {
      if (!valid[k]) {
        out[x + int(k)] = factor;
        continue;
      }
      for (size_t c = 0; c < 6; ++c) arrays[c][samples->count] = lanes[c][k];
      samples->column[samples->count] = x + int(k);
      samples->material[samples->count++] = s.material;
    }
  }
}

// Samples the gathered pixels, one call per stretch of one material, and writes factor × texture.
void resolve_samples(const std::vector<MaterialLook>& looks, RowSamples* samples, glm::vec3* out) {
  for (size_t first = 0; first < samples->count;) {
    const int32_t m = samples->material[first];
    size_t last = first + 1;
    while (last < samples->count && samples->material[last] == m) ++last;
    const MaterialLook& look = looks[size_t(m)];
    look.sampler->sample(samples->span(first, last - first), &samples->color[first]);
    // glm::clamp(factor · rgb, 0, 1) on four lanes at once (the fourth is dropped).
    const Float4 factor([&](auto k) { return k < 3 ? look.factor[int(k)] : 0.0f; });
    for (size_t i = first; i < last; ++i) {
      Float4 c = factor * load4(samples->color[i]);
      where(c < 0.0f, c) = 0.0f;
      where(c > 1.0f, c) = 1.0f;
      alignas(16) float rgb[kLanes];
      c.copy_to(rgb, stdx::vector_aligned);
      out[samples->column[i]] = glm::vec3(rgb[0], rgb[1], rgb[2]);
    }
    first = last;
  }
  samples->count = 0;
}

}  // namespace

bool has_appearance(const Mesh& mesh) {
  if (mesh.materials.empty() || mesh.face_materials.size() != mesh.triangles.size()) return false;
  return std::any_of(mesh.face_materials.begin(), mesh.face_materials.end(),
                     [&](int32_t m) { return m >= 0 && size_t(m) < mesh.materials.size(); });
}

void resolve_appearance(const Mesh& mesh, const std::vector<glm::vec4>& clip, const Image<int32_t>& face_id,
                        const AppearanceParams& params, Image<glm::vec3>* albedo) {
  if (!has_appearance(mesh)) return;
  const std::vector<MaterialLook> looks = material_looks(mesh, params.textures);
  const int w = albedo->width, h = albedo->height;
  // d(ndc)/d(pixel): x grows right, ndc y grows up while pixel rows grow down.
  const glm::vec2 step(2.0f / float(w), -2.0f / float(h));
  // Pixel centres' ndc x, with a group of lanes to spare past the last column.
  std::vector<float> ndc_xs(size_t(w) + kLanes);
  for (size_t x = 0; x < ndc_xs.size(); ++x) ndc_xs[x] = 2.0f * (float(x) + 0.5f) / float(w) - 1.0f;
  const size_t bands = size_t((h + kBandRows - 1) / kBandRows);
  parallel_for(bands, params.threads, [&](size_t band) {
    RowSamples samples(w);
    std::vector<FaceState> faces_seen(kCachedFaces);
    const int y_end = std::min(h, int(band + 1) * kBandRows);
    for (int y = int(band) * kBandRows; y < y_end; ++y) {
      const float ndc_y = 1.0f - 2.0f * (float(y) + 0.5f) / float(h);
      const int32_t* faces = &face_id.pixels[face_id.index(0, y)];
      glm::vec3* out = &albedo->pixels[albedo->index(0, y)];
      for (int x = 0, end = 0; x < w; x = end) {
        const int32_t f = faces[x];
        for (end = x + 1; end < w && faces[end] == f;) ++end;
        if (f < 0) continue;
        FaceState& state = faces_seen[size_t(f) % kCachedFaces];
        if (state.face != f) state = face_state(mesh, clip, looks, f, step);
        if (state.material < 0) continue;
        const MaterialLook& look = looks[size_t(state.material)];
        if (state.textured)
          interpolate_run(state, x, end, ndc_xs.data(), ndc_y, look.factor, &samples, out);
        else if (params.factors)
          std::fill(out + x, out + end, look.factor);
      }
      resolve_samples(looks, &samples, out);
    }
  });
}

}  // namespace relievo
