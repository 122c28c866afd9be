#include "strokes/sampler_kernels.h"

#include <algorithm>
#include <cstring>

#include "strokes/poisson_sampler.h"
#include "strokes/sampler_avx512.h"
#include "strokes/sampler_grid.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

// Function multi-versioning: GCC and Clang on x86-64 with an ifunc-capable C library build each
// RELIEVO_SIMD_CLONES function for AVX2 and the baseline and pick one when the program loads. Where the
// processor has AVX-512, the kernels of sampler_avx512.cpp run instead.
#if defined(__x86_64__) && defined(__gnu_linux__) && !defined(__clang_analyzer__)
#define RELIEVO_SIMD_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define RELIEVO_SIMD_CLONES
#endif

namespace relievo::sampler_detail {

namespace {

// hit[t] = -1 when candidate t lies closer than its radius to one of the points, else 0.
RELIEVO_SIMD_CLONES
void conflict_lanes(const float* __restrict cx, const float* __restrict cy, const float* __restrict cr2,
                    const float* __restrict qx, const float* __restrict qy, size_t n, int32_t* __restrict hit) {
  int32_t lanes[kLanes] = {};
  for (size_t j = 0; j < n; ++j) {
    const float x = qx[j], y = qy[j];
    for (size_t t = 0; t < kLanes; ++t) {
      const float dx = cx[t] - x, dy = cy[t] - y;
      lanes[t] |= -int32_t(dx * dx + dy * dy < cr2[t]);
    }
  }
  for (size_t t = 0; t < kLanes; ++t) hit[t] = lanes[t];
}

// Bit t set where hit[t] == 0 and radius[t] > 0.
uint32_t survivors(const int32_t* hit, const float* radius) {
  uint32_t bits = 0;
#if defined(__SSE2__)
  for (size_t g = 0; g < kLanes / 4; ++g) {
    const __m128 clear = _mm_castsi128_ps(
        _mm_cmpeq_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(hit + 4 * g)), _mm_setzero_si128()));
    const __m128 on_canvas = _mm_cmpgt_ps(_mm_loadu_ps(radius + 4 * g), _mm_setzero_ps());
    bits |= uint32_t(_mm_movemask_ps(_mm_and_ps(clear, on_canvas))) << (4 * g);
  }
#else
  for (size_t t = 0; t < kLanes; ++t) bits |= uint32_t(hit[t] == 0 && radius[t] > 0.0f) << t;
#endif
  return bits;
}

}  // namespace

uint32_t surviving_lanes_portable(const float* cx, const float* cy, const float* cr, const float* cr2,
                                  const float* qx, const float* qy, size_t n) {
  alignas(64) int32_t hit[kLanes];
  conflict_lanes(cx, cy, cr2, qx, qy, n, hit);
  return survivors(hit, cr);
}

uint32_t surviving_lanes(const float* cx, const float* cy, const float* cr, const float* cr2, const float* qx,
                         const float* qy, size_t n) {
  if (has_avx512()) return surviving_lanes_avx512(cx, cy, cr, cr2, qx, qy, n);
  return surviving_lanes_portable(cx, cy, cr, cr2, qx, qy, n);
}

RELIEVO_SIMD_CLONES
float throw_candidates_portable(const Throw& parent, const RadiusImage& radius, const float* __restrict dir_x,
                       const float* __restrict dir_y, size_t count, float* __restrict cx,
                       float* __restrict cy, float* __restrict cr, float* __restrict cr2) {
  const float px = parent.x, py = parent.y, r = parent.radius;
  const uint32_t key = parent.key;
  const float* __restrict values = radius.values + radius.border * radius.stride + radius.border;
  const int stride = int(radius.stride);
  for (size_t t = 0; t < count; ++t) {
    const uint32_t h = candidate_bits(key, uint32_t(t));
    const uint32_t direction = h >> 20;
    const float distance = r * (1.0f + float(int32_t(h & 0xfffffu)) * (1.0f / 1048576.0f));
    const float x = px + dir_x[direction] * distance, y = py + dir_y[direction] * distance;
    const float rc = values[floor_int(y) * stride + floor_int(x)];
    cx[t] = x;
    cy[t] = y;
    cr[t] = rc;
    cr2[t] = rc * rc;
  }
  float largest[kLanes] = {};
  for (size_t first = 0; first < count; first += kLanes)
    for (size_t t = 0; t < kLanes; ++t) largest[t] = largest[t] > cr[first + t] ? largest[t] : cr[first + t];
  float result = 0.0f;
  for (size_t t = 0; t < kLanes; ++t) result = result > largest[t] ? result : largest[t];
  return result;
}

float throw_candidates(const Throw& parent, const RadiusImage& radius, const float* dir_x, const float* dir_y,
                       size_t count, float* cx, float* cy, float* cr, float* cr2) {
  if (has_avx512()) return throw_candidates_avx512(parent, radius, dir_x, dir_y, count, cx, cy, cr, cr2);
  return throw_candidates_portable(parent, radius, dir_x, dir_y, count, cx, cy, cr, cr2);
}

size_t keep_near_portable(float* __restrict qx, float* __restrict qy, size_t n, float x, float y, float rho) {
  size_t kept = 0;
  for (size_t j = 0; j < n; ++j) {
    const float px = qx[j], py = qy[j], dx = px - x, dy = py - y;
    qx[kept] = px;
    qy[kept] = py;
    kept += size_t(dx * dx + dy * dy < rho * rho);
  }
  return kept;
}

size_t keep_near(float* qx, float* qy, size_t n, float x, float y, float rho) {
  if (has_avx512()) return keep_near_avx512(qx, qy, n, x, y, rho);
  return keep_near_portable(qx, qy, n, x, y, rho);
}

Collected collect_cells_portable(const CellBox& box, float x, float y, float rho, float* __restrict near_x,
                                 float* __restrict near_y, size_t* __restrict overflowed) {
  Collected out;
  for (int row = 0; row < box.rows; ++row)
    for (int col = 0; col < box.cols; ++col) {
      const size_t at = box.first + size_t(row) * box.stride + size_t(col);
      const uint32_t count = box.counts[at];
      if (count > kCellSlots) {
        overflowed[out.overflowed++] = at;
        continue;
      }
      const float* cell = box.cells + 2 * kCellSlots * at;
      for (uint32_t slot = 0; slot < count; ++slot) {
        const float px = cell[slot], py = cell[kCellSlots + slot], dx = px - x, dy = py - y;
        near_x[out.points] = px;
        near_y[out.points] = py;
        out.points += size_t(dx * dx + dy * dy < rho * rho);
      }
    }
  return out;
}

Collected collect_cells(const CellBox& box, float x, float y, float rho, float* near_x, float* near_y,
                        size_t* overflowed) {
  if (has_avx512()) return collect_cells_avx512(box, x, y, rho, near_x, near_y, overflowed);
  return collect_cells_portable(box, x, y, rho, near_x, near_y, overflowed);
}

void clear_disks_portable(uint8_t* open, int width, int height, const Seed* seeds, size_t count) {
  alignas(16) int32_t starts[4], ends[4];
  for (size_t i = 0; i < count; ++i) {
    const float x = seeds[i].position.x, y = seeds[i].position.y, r = seeds[i].radius;
    const auto [y0, y1] = disk_rows(y, r, height);
    for (int row = y0; row <= y1; row += 4) {
      disk_spans(row, x, y, r, width, starts, ends);
      for (int j = 0, rows = std::min(4, y1 - row + 1); j < rows; ++j)
        if (ends[j] >= starts[j])
          std::memset(open + size_t(row + j) * size_t(width) + size_t(starts[j]), 0,
                      size_t(ends[j] - starts[j] + 1));
    }
  }
}

void clear_disks(uint8_t* open, int width, int height, const Seed* seeds, size_t count) {
  if (has_avx512()) return clear_disks_avx512(open, width, height, seeds, count);
  clear_disks_portable(open, width, height, seeds, count);
}

void fill_radius_row(float* __restrict row, const float* __restrict detail, const uint8_t* __restrict mask,
                     size_t n, float r_max, float slope, float outside) {
  size_t x = 0;
#if defined(__SSE2__)
  // Written out: the compiler keeps the selects below as branches.
  const __m128 base = _mm_set1_ps(r_max), step = _mm_set1_ps(slope), off = _mm_set1_ps(outside);
  const __m128 zero = _mm_setzero_ps(), one = _mm_set1_ps(1.0f);
  for (; x + 16 <= n; x += 16) {
    const __m128i empty =
        _mm_cmpeq_epi8(_mm_loadu_si128(reinterpret_cast<const __m128i*>(mask + x)), _mm_setzero_si128());
    const __m128i low = _mm_unpacklo_epi8(empty, empty), high = _mm_unpackhi_epi8(empty, empty);
    const __m128i lanes[4] = {_mm_unpacklo_epi16(low, low), _mm_unpackhi_epi16(low, low),
                              _mm_unpacklo_epi16(high, high), _mm_unpackhi_epi16(high, high)};
    for (size_t i = 0; i < 4; ++i) {
      const __m128 d = _mm_loadu_ps(detail + x + 4 * i);
      const __m128 c = _mm_min_ps(_mm_and_ps(d, _mm_cmpgt_ps(d, zero)), one);  // NaN and d <= 0 give 0
      const __m128 inside = _mm_add_ps(base, _mm_mul_ps(step, c));
      const __m128 outer = _mm_castsi128_ps(lanes[i]);
      _mm_storeu_ps(row + x + 4 * i, _mm_or_ps(_mm_and_ps(outer, off), _mm_andnot_ps(outer, inside)));
    }
  }
#endif
  for (; x < n; ++x) row[x] = mask[x] != 0 ? r_max + slope * clamp_detail(detail[x]) : outside;
}


}  // namespace relievo::sampler_detail
