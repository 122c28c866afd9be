// TextureSampler (texture.h): samples four at a time. The coordinate arithmetic (transform, footprint,
// wrap, texel positions) runs in SIMD lanes, one sample per lane and no lane reading another, so a colour
// does not depend on which samples share its group; texel reads and the bilinear blend run per sample
// with the four channels in one register.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/error.h"
#include "core/float4.h"
#include "mesh/texture.h"

namespace relievo {

namespace {

namespace stdx = std::experimental;
using Int4 = stdx::simd<int, stdx::simd_abi::deduce_t<int, 4>>;
constexpr size_t kLanes = 4;

// The lane helpers below are a few vector instructions each; called out of line, their Float4 arguments
// and results travel through memory, which costs more than the work.
#define RELIEVO_LANES [[gnu::always_inline]] inline

// Texel index folded into [0, n) by the wrap mode. The coordinate lies within one period of the wrap
// already (fold_lanes), so the index lies within a period of [0, n) and comparisons replace division.
int wrap_index(int i, int n, TextureWrap wrap) {
  switch (wrap) {
    case TextureWrap::clamp:
      return std::clamp(i, 0, n - 1);
    case TextureWrap::mirror: {
      int m = i < 0 ? -1 - i : i;  // GL's mirrored repeat: texel -1 mirrors texel 0
      if (m >= 2 * n) m = std::min(m - 2 * n, 2 * n - 1);
      return m < n ? m : 2 * n - 1 - m;
    }
    case TextureWrap::repeat:
    default:
      return i < 0 ? std::min(i + n, n - 1) : (i >= n ? std::max(i - n, 0) : i);
  }
}

// wrap_index for repeat in every lane, for indices in [-n, 2n).
RELIEVO_LANES Int4 wrap_repeat(const Int4& i, const Int4& n) {
  Int4 wrapped = i;
  where(i < 0, wrapped) = i + n;
  where(i >= n, wrapped) = i - n;
  return wrapped;
}

// std::floor in every lane: truncation through int, less one where that went up. Magnitudes of 2^23 and
// beyond are integers already; they, ±0 and non-finite values are their own floor.
RELIEVO_LANES Float4 floor_lanes(const Float4& x) {
  const Float4::mask_type own = !(stdx::abs(x) < 8388608.0f) || x == 0.0f;
  Float4 small = x;
  where(own, small) = 0.0f;
  const Float4 truncated = stdx::static_simd_cast<Float4>(stdx::static_simd_cast<Int4>(small));
  Float4 f = truncated;
  where(truncated > small, f) = truncated - 1.0f;
  where(own, f) = x;
  return f;
}

// std::floor for |x| < 2^31 that are not −0 (texel positions): truncation through int, less one where
// that went up.
RELIEVO_LANES Float4 floor_texel(const Float4& x) {
  const Float4 truncated = stdx::static_simd_cast<Float4>(stdx::static_simd_cast<Int4>(x));
  Float4 f = truncated;
  where(truncated > x, f) = truncated - 1.0f;
  return f;
}

// Brings coordinates into one period of the wrap mode, so that texel indices stay small integers
// whatever the model's coordinates; NaN reads as 0, +∞ as 1, −∞ as 0.
RELIEVO_LANES Float4 fold_lanes(const Float4& u, TextureWrap wrap) {
  Float4 folded;
  switch (wrap) {
    case TextureWrap::clamp:  // std::clamp(u, -1, 2)
      folded = u;
      where(u > 2.0f, folded) = 2.0f;
      where(u < -1.0f, folded) = -1.0f;
      break;
    case TextureWrap::mirror:
      folded = u - 2.0f * floor_lanes(0.5f * u);
      break;
    case TextureWrap::repeat:
    default:
      folded = u - floor_lanes(u);
  }
  const Float4::mask_type finite = stdx::isfinite(u);
  if (!all_of(finite)) {
    where(!finite, folded) = 0.0f;
    where(!finite && u > 0.0f, folded) = 1.0f;
  }
  return folded;
}

// Where each lane's read of one level falls: the level, the wrapped texel columns and rows of its 2×2
// footprint, and the weights of the second column and row. A nearest read is a footprint of one texel
// (second column and row equal to the first, weights 0), which blends to that texel exactly.
struct LaneReads {
  alignas(16) int level[kLanes] = {};
  alignas(16) int x0[kLanes], x1[kLanes], y0[kLanes], y1[kLanes];
  alignas(16) float tx[kLanes], ty[kLanes];
};

// Texel position of folded coordinates along one axis of each lane's level: first texel, second texel
// and the second's weight, as integers still to be wrapped. Folded coordinates lie in [-1, 2] and levels
// are at most kMaxTextureSide wide, so positions are small; t − 0.5 is never −0, and the floor of t is
// only converted to an integer, where the sign of a zero is lost anyway.
RELIEVO_LANES void locate_axis(const Float4& folded, const Float4& size, const Float4::mask_type& nearest,
                               Int4* first, Int4* second, float* weight) {
  const Float4 t = folded * size;
  const Float4 f = t - 0.5f;
  Float4 lower = floor_texel(f), w = f - lower, upper = lower + 1.0f;
  if (any_of(nearest)) {
    where(nearest, lower) = floor_texel(t);
    where(nearest, upper) = lower;
    where(nearest, w) = 0.0f;
  }
  w.copy_to(weight, stdx::vector_aligned);
  *first = stdx::static_simd_cast<Int4>(lower);
  *second = stdx::static_simd_cast<Int4>(upper);
}

RELIEVO_LANES void wrap_axis(const Int4& first, const Int4& second, const Float4& size, TextureWrap wrap,
                             int* a, int* b) {
  const Int4 n = stdx::static_simd_cast<Int4>(size);
  if (wrap == TextureWrap::repeat) {
    wrap_repeat(first, n).copy_to(a, stdx::vector_aligned);
    wrap_repeat(second, n).copy_to(b, stdx::vector_aligned);
    return;
  }
  for (size_t k = 0; k < kLanes; ++k) {
    a[k] = wrap_index(first[k], n[k], wrap);
    b[k] = wrap_index(second[k], n[k], wrap);
  }
}

template <class Level>
RELIEVO_LANES void locate(const Float4& u, const Float4& v, const Float4::mask_type& nearest,
                          const std::vector<Level>& levels, TextureWrap wrap_s, TextureWrap wrap_t,
                          LaneReads* reads) {
  const Float4 w([&](auto k) { return levels[size_t(reads->level[k])].width_texels; });
  const Float4 h([&](auto k) { return levels[size_t(reads->level[k])].height_texels; });
  Int4 first, second;
  locate_axis(u, w, nearest, &first, &second, reads->tx);
  wrap_axis(first, second, w, wrap_s, reads->x0, reads->x1);
  locate_axis(v, h, nearest, &first, &second, reads->ty);
  wrap_axis(first, second, h, wrap_t, reads->y0, reads->y1);
}

// One lane's bilinear read of one level. It also prefetches the footprint's next texel row in the
// direction the rows of pixels take through the texture (rows_down: the texel rows per pixel row, whose
// sign is what counts): new texel rows enter the footprint as the rows of pixels advance, where the
// processor's own prefetcher, following the addresses along a row of pixels, does not look. That row may
// lie just outside the level; a prefetch never faults, so its address is formed as an integer.
template <class Level>
RELIEVO_LANES Float4 bilinear(const Level& level, float rows_down, const LaneReads& r, size_t k) {
  const glm::vec4* row0 = level.texels + size_t(r.y0[k]) * level.width;
  const glm::vec4* row1 = level.texels + size_t(r.y1[k]) * level.width;
  const intptr_t row_bytes = intptr_t(level.width * sizeof(glm::vec4));
  const intptr_t next = rows_down < 0.0f ? reinterpret_cast<intptr_t>(row0) - row_bytes
                                         : reinterpret_cast<intptr_t>(row1) + row_bytes;
  __builtin_prefetch(reinterpret_cast<const void*>(next + intptr_t(size_t(r.x0[k]) * sizeof(glm::vec4))));
  const Float4 a = load4(row0[r.x0[k]]), b = load4(row0[r.x1[k]]);
  const Float4 c = load4(row1[r.x0[k]]), d = load4(row1[r.x1[k]]);
  const float tx = r.tx[k], ty = r.ty[k];
  return (a * (1.0f - tx) + b * tx) * (1.0f - ty) + (c * (1.0f - tx) + d * tx) * ty;
}

}  // namespace

TextureSampler::TextureSampler(const MeshTexture& texture, const MeshMaterial& material)
    : wrap_s_(material.wrap_s),
      wrap_t_(material.wrap_t),
      mag_(material.mag_filter),
      min_(material.min_filter) {
  if (texture.image.empty()) throw InputError("texture '" + texture.source + "' has no pixels to sample");
  if (texture.linear_levels.size() != texture.mips.size() + 1) own_levels_ = linear_chain(texture);
  for (const Image<glm::vec4>& level : own_levels_.empty() ? texture.linear_levels : own_levels_) {
    levels_.push_back({level.pixels.data(), size_t(level.width), float(level.width), float(level.height)});
  }
  // KHR_texture_transform's T · R · S; rotating by +r maps (1, 0) to (cos r, −sin r) in uv, which is the
  // extension's "counter-clockwise" with v pointing down (its example: offset (0, 1), rotation π/2 and
  // scale ½ read the lower-left quadrant).
  const TextureTransform& t = material.transform;
  const float c = std::cos(t.rotation), s = std::sin(t.rotation);
  linear_ = glm::mat2(c, -s, s, c) * glm::mat2(t.scale.x, 0.0f, 0.0f, t.scale.y);
  offset_ = t.offset;
}

glm::vec4 TextureSampler::sample(glm::vec2 uv, glm::vec2 duv_dx, glm::vec2 duv_dy) const {
  const TexcoordSpan span{1, &uv.x, &uv.y, &duv_dx.x, &duv_dx.y, &duv_dy.x, &duv_dy.y};
  glm::vec4 color;
  sample(span, &color);
  return color;
}

// The reads of one group of lanes, worked out before any texel is fetched.
struct TextureSampler::LanePlan {
  size_t count = 0;
  LaneReads first, second;  // the level read by every lane, and the next one where `both`
  alignas(16) float blend[kLanes] = {};
  bool both[kLanes] = {};
  alignas(16) float rows_down[kLanes] = {};  // texel rows (of level 0) per step down a row of pixels
};

void TextureSampler::sample(const TexcoordSpan& span, glm::vec4* out) const {
  LanePlan plan;
  for (size_t i = 0; i < span.count; i += kLanes) {
    const float* const lanes[6] = {span.u + i,     span.v + i,     span.du_dx + i,
                                   span.dv_dx + i, span.du_dy + i, span.dv_dy + i};
    plan_lanes(lanes, std::min(kLanes, span.count - i), &plan);
    read_lanes(plan, out + i);
  }
}

void TextureSampler::plan_lanes(const float* const in[6], size_t count, LanePlan* plan) const {
  Float4 lane[6];
  if (count == kLanes) {
    for (size_t c = 0; c < 6; ++c) lane[c].copy_from(in[c], stdx::element_aligned);
  } else {  // the missing lanes read (0, 0) magnified and are dropped
    for (size_t c = 0; c < 6; ++c) lane[c] = Float4([&](auto k) { return k < count ? in[c][k] : 0.0f; });
  }
  const Float4 &u = lane[0], &v = lane[1], &du_dx = lane[2], &dv_dx = lane[3], &du_dy = lane[4],
               &dv_dy = lane[5];
  // transformed(), linear_ · duv · size and OpenGL's ρ², written out per component as glm computes them.
  const float m00 = linear_[0][0], m01 = linear_[0][1], m10 = linear_[1][0], m11 = linear_[1][1];
  const float w0 = levels_[0].width_texels, h0 = levels_[0].height_texels;
  const Float4 dxu = (m00 * du_dx + m10 * dv_dx) * w0, dxv = (m01 * du_dx + m11 * dv_dx) * h0;
  const Float4 dyu = (m00 * du_dy + m10 * dv_dy) * w0, dyv = (m01 * du_dy + m11 * dv_dy) * h0;
  const Float4 rho_x = dxu * dxu + dxv * dxv, rho_y = dyu * dyu + dyv * dyv;
  Float4 rho_squared = rho_x;  // std::max(rho_x, rho_y)
  where(rho_x < rho_y, rho_squared) = rho_y;
  // Magnification (λ = log2 ρ ≤ 0, or an unknown footprint) reads level 0 with the mag filter; the rest
  // blend the two levels around λ (trilinear), each read with the min filter.
  const Float4::mask_type magnified = !(rho_squared > 1.0f);
  alignas(16) float rho[kLanes];
  rho_squared.copy_to(rho, stdx::vector_aligned);
  dyv.copy_to(plan->rows_down, stdx::vector_aligned);
  plan->count = count;
  LaneReads &first = plan->first, &second = plan->second;
  const float top = float(levels_.size() - 1);
  for (size_t k = 0; k < kLanes; ++k) {
    float blend = 0.0f;
    int lower = 0;
    if (rho[k] > 1.0f) {
      const float lod = std::min(0.5f * std::log2(rho[k]), top);
      lower = int(lod);
      blend = lod - float(lower);
    }
    plan->blend[k] = blend;
    plan->both[k] = !(blend <= 0.0f) && lower + 1 < int(levels_.size());
    first.level[k] = lower;
    second.level[k] = plan->both[k] ? lower + 1 : lower;
  }
  const Float4 pu = m00 * u + m10 * v + offset_.x, pv = m01 * u + m11 * v + offset_.y;
  const Float4 fu = fold_lanes(pu, wrap_s_), fv = fold_lanes(pv, wrap_t_);
  const bool mag_nearest = mag_ == TextureFilter::nearest, min_nearest = min_ == TextureFilter::nearest;
  const Float4::mask_type first_nearest =
      (magnified && Float4::mask_type(mag_nearest)) || (!magnified && Float4::mask_type(min_nearest));
  locate(fu, fv, first_nearest, levels_, wrap_s_, wrap_t_, &first);
  if (std::any_of(plan->both, plan->both + count, [](bool b) { return b; }))
    locate(fu, fv, Float4::mask_type(min_nearest), levels_, wrap_s_, wrap_t_, &second);
}

void TextureSampler::read_lanes(const LanePlan& plan, glm::vec4* out) const {
  for (size_t k = 0; k < plan.count; ++k) {
    const size_t first = size_t(plan.first.level[k]);
    Float4 color = bilinear(levels_[first], plan.rows_down[k], plan.first, k);
    if (plan.both[k]) {
      const size_t second = size_t(plan.second.level[k]);
      const Float4 next = bilinear(levels_[second], plan.rows_down[k], plan.second, k);
      color = color + (next - color) * plan.blend[k];
    }
    color.copy_to(&out[k].x, stdx::element_aligned);
  }
}

}  // namespace relievo
