#include "strokes/sampler_avx512.h"

#include <algorithm>
#include <cstdint>
#include <cstring>

#include "strokes/sampler_grid.h"

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
// GCC 12's AVX-512 intrinsics start some results from deliberately undefined registers
// (_mm512_undefined_ps), which its uninitialised-use warnings flag once they are inlined here.
#if !defined(__clang__)
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <immintrin.h>
#define RELIEVO_AVX512 __attribute__((target("avx512f,avx512vl,avx512bw")))
#define RELIEVO_HAS_AVX512_KERNELS 1
#else
#define RELIEVO_HAS_AVX512_KERNELS 0
#endif

namespace relievo::sampler_detail {

#if RELIEVO_HAS_AVX512_KERNELS

bool has_avx512() {
  static const bool available = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
                                __builtin_cpu_supports("avx512bw");
  return available;
}

RELIEVO_AVX512
float throw_candidates_avx512(const Throw& parent, const RadiusImage& radius, const float* dir_x,
                              const float* dir_y, size_t count, float* cx, float* cy, float* cr, float* cr2) {
  const float* values = radius.values + radius.border * radius.stride + radius.border;
  const __m512 px = _mm512_set1_ps(parent.x), py = _mm512_set1_ps(parent.y);
  const __m512 r = _mm512_set1_ps(parent.radius);
  const __m512i key = _mm512_set1_epi32(int(parent.key)), stride = _mm512_set1_epi32(int(radius.stride));
  const __m512i weyl = _mm512_set1_epi32(int(0x9e3779b9u)), low_bits = _mm512_set1_epi32(0xfffff);
  const __m512i mix1 = _mm512_set1_epi32(int(0x85ebca6bu)), mix2 = _mm512_set1_epi32(int(0xc2b2ae35u));
  const __m512 one = _mm512_set1_ps(1.0f), step = _mm512_set1_ps(1.0f / 1048576.0f);
  __m512i index = _mm512_setr_epi32(1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16);  // t + 1
  __m512 largest = _mm512_setzero_ps();
  for (size_t t = 0; t < count; t += 16) {
    // candidate_bits, lane by lane.
    __m512i h = _mm512_add_epi32(key, _mm512_mullo_epi32(index, weyl));
    index = _mm512_add_epi32(index, _mm512_set1_epi32(16));
    h = _mm512_xor_si512(h, _mm512_srli_epi32(h, 16));
    h = _mm512_mullo_epi32(h, mix1);
    h = _mm512_xor_si512(h, _mm512_srli_epi32(h, 13));
    h = _mm512_mullo_epi32(h, mix2);
    h = _mm512_xor_si512(h, _mm512_srli_epi32(h, 16));
    const __m512i direction = _mm512_srli_epi32(h, 20);
    const __m512 fraction = _mm512_mul_ps(_mm512_cvtepi32_ps(_mm512_and_si512(h, low_bits)), step);
    const __m512 distance = _mm512_mul_ps(r, _mm512_add_ps(one, fraction));
    const __m512 dx = _mm512_i32gather_ps(direction, dir_x, 4), dy = _mm512_i32gather_ps(direction, dir_y, 4);
    const __m512 x = _mm512_add_ps(px, _mm512_mul_ps(dx, distance));
    const __m512 y = _mm512_add_ps(py, _mm512_mul_ps(dy, distance));
    const __m512i column = _mm512_cvt_roundps_epi32(x, _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC);
    const __m512i row = _mm512_cvt_roundps_epi32(y, _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC);
    const __m512i pixel = _mm512_add_epi32(_mm512_mullo_epi32(row, stride), column);
    const __m512 rc = _mm512_i32gather_ps(pixel, values, 4);
    _mm512_storeu_ps(cx + t, x);
    _mm512_storeu_ps(cy + t, y);
    _mm512_storeu_ps(cr + t, rc);
    _mm512_storeu_ps(cr2 + t, _mm512_mul_ps(rc, rc));
    largest = _mm512_max_ps(largest, rc);
  }
  return _mm512_reduce_max_ps(largest);
}

RELIEVO_AVX512
size_t keep_near_avx512(float* qx, float* qy, size_t n, float x, float y, float rho) {
  const __m512 cx = _mm512_set1_ps(x), cy = _mm512_set1_ps(y), rho2 = _mm512_set1_ps(rho * rho);
  size_t kept = 0;
  for (size_t j = 0; j < n; j += 16) {
    const __mmask16 lanes = n - j >= 16 ? __mmask16(0xffff) : __mmask16((1u << (n - j)) - 1u);
    const __m512 px = _mm512_maskz_loadu_ps(lanes, qx + j), py = _mm512_maskz_loadu_ps(lanes, qy + j);
    const __m512 dx = _mm512_sub_ps(px, cx), dy = _mm512_sub_ps(py, cy);
    const __m512 d2 = _mm512_add_ps(_mm512_mul_ps(dx, dx), _mm512_mul_ps(dy, dy));
    const __mmask16 near = _mm512_mask_cmp_ps_mask(lanes, d2, rho2, _CMP_LT_OQ);
    // Compress into a register, then store whole: the memory form of compress is slow on some cores.
    _mm512_storeu_ps(qx + kept, _mm512_maskz_compress_ps(near, px));
    _mm512_storeu_ps(qy + kept, _mm512_maskz_compress_ps(near, py));
    kept += size_t(__builtin_popcount(unsigned(near)));
  }
  return kept;
}

RELIEVO_AVX512
Collected collect_cells_avx512(const CellBox& box, float x, float y, float rho, float* near_x, float* near_y,
                               size_t* overflowed) {
  const __m256 cx = _mm256_set1_ps(x), cy = _mm256_set1_ps(y), rho2 = _mm256_set1_ps(rho * rho);
  Collected out;
  // One loop over the whole box, the row change folded into the step: its exit is the only branch the
  // predictor cannot learn.
  const size_t next_row = box.stride - size_t(box.cols) + 1;
  size_t at = box.first;
  for (int i = box.rows * box.cols, col = 0; i > 0; --i) {
    const uint32_t count = box.counts[at];
    if (count > kCellSlots) [[unlikely]] {
      overflowed[out.overflowed++] = at;
    } else {
      const float* cell = box.cells + 2 * kCellSlots * at;
      const __m256 px = _mm256_loadu_ps(cell), py = _mm256_loadu_ps(cell + kCellSlots);
      const __m256 dx = _mm256_sub_ps(px, cx), dy = _mm256_sub_ps(py, cy);
      const __m256 d2 = _mm256_add_ps(_mm256_mul_ps(dx, dx), _mm256_mul_ps(dy, dy));
      const __mmask8 in_use = __mmask8((1u << count) - 1u);
      const __mmask8 near = _mm256_mask_cmp_ps_mask(in_use, d2, rho2, _CMP_LT_OQ);
      // Compress into a register, then store whole: the memory form of compress is slow on some cores.
      _mm256_storeu_ps(near_x + out.points, _mm256_maskz_compress_ps(near, px));
      _mm256_storeu_ps(near_y + out.points, _mm256_maskz_compress_ps(near, py));
      out.points += size_t(__builtin_popcount(unsigned(near)));
    }
    const bool wrap = ++col == box.cols;
    col = wrap ? 0 : col;
    at += wrap ? next_row : 1;
  }
  return out;
}

RELIEVO_AVX512
uint32_t surviving_lanes_avx512(const float* cx, const float* cy, const float* cr, const float* cr2,
                                const float* qx, const float* qy, size_t n) {
  static_assert(kLanes == 32);
  const __m512 x0 = _mm512_loadu_ps(cx), x1 = _mm512_loadu_ps(cx + 16);
  const __m512 y0 = _mm512_loadu_ps(cy), y1 = _mm512_loadu_ps(cy + 16);
  const __m512 r0 = _mm512_loadu_ps(cr2), r1 = _mm512_loadu_ps(cr2 + 16);
  __mmask16 hit0 = 0, hit1 = 0;
  for (size_t j = 0; j < n; ++j) {
    const __m512 x = _mm512_set1_ps(qx[j]), y = _mm512_set1_ps(qy[j]);
    const __m512 ax = _mm512_sub_ps(x0, x), ay = _mm512_sub_ps(y0, y);
    const __m512 bx = _mm512_sub_ps(x1, x), by = _mm512_sub_ps(y1, y);
    hit0 |= _mm512_cmp_ps_mask(_mm512_add_ps(_mm512_mul_ps(ax, ax), _mm512_mul_ps(ay, ay)), r0, _CMP_LT_OQ);
    hit1 |= _mm512_cmp_ps_mask(_mm512_add_ps(_mm512_mul_ps(bx, bx), _mm512_mul_ps(by, by)), r1, _CMP_LT_OQ);
  }
  const __m512 zero = _mm512_setzero_ps();
  const __mmask16 on0 = _mm512_cmp_ps_mask(_mm512_loadu_ps(cr), zero, _CMP_GT_OQ);
  const __mmask16 on1 = _mm512_cmp_ps_mask(_mm512_loadu_ps(cr + 16), zero, _CMP_GT_OQ);
  return (uint32_t(on0 & ~hit0) | (uint32_t(on1 & ~hit1) << 16));
}

RELIEVO_AVX512
void clear_disks_avx512(uint8_t* open, int width, int height, const Seed* seeds, size_t count) {
  alignas(16) int32_t starts[4], ends[4];
  const __m256i zero = _mm256_setzero_si256();
  for (size_t i = 0; i < count; ++i) {
    const float x = seeds[i].position.x, y = seeds[i].position.y, r = seeds[i].radius;
    const auto [y0, y1] = disk_rows(y, r, height);
    for (int row = y0; row <= y1; row += 4) {
      disk_spans(row, x, y, r, width, starts, ends);
      for (int j = 0, rows = std::min(4, y1 - row + 1); j < rows; ++j) {
        const int length = ends[j] - starts[j] + 1;  // <= 0: the row misses the disk's pixel centres
        uint8_t* at = open + size_t(row + j) * size_t(width) + size_t(starts[j]);
        if (length <= 32) [[likely]] {
          const __mmask32 span = length > 0 ? __mmask32((uint64_t(1) << length) - 1u) : __mmask32(0);
          _mm256_mask_storeu_epi8(at, span, zero);
        } else {
          std::memset(at, 0, size_t(length));
        }
      }
    }
  }
}

#else

bool has_avx512() { return false; }

void clear_disks_avx512(uint8_t* open, int width, int height, const Seed* seeds, size_t count) {
  clear_disks_portable(open, width, height, seeds, count);
}

uint32_t surviving_lanes_avx512(const float* cx, const float* cy, const float* cr, const float* cr2,
                                const float* qx, const float* qy, size_t n) {
  return surviving_lanes_portable(cx, cy, cr, cr2, qx, qy, n);
}

Collected collect_cells_avx512(const CellBox& box, float x, float y, float rho, float* near_x, float* near_y,
                               size_t* overflowed) {
  return collect_cells_portable(box, x, y, rho, near_x, near_y, overflowed);
}

float throw_candidates_avx512(const Throw& parent, const RadiusImage& radius, const float* dir_x,
                              const float* dir_y, size_t count, float* cx, float* cy, float* cr, float* cr2) {
  return throw_candidates_portable(parent, radius, dir_x, dir_y, count, cx, cy, cr, cr2);
}

size_t keep_near_avx512(float* qx, float* qy, size_t n, float x, float y, float rho) {
  return keep_near_portable(qx, qy, n, x, y, rho);
}

#endif

}  // namespace relievo::sampler_detail
