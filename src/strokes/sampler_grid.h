// Internal to the Poisson sampler: scratch storage, its branch-free 4×4 distance screen and the coverage
// bitmap its gap scan reads.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <new>
#include <type_traits>
#include <vector>

#include "core/memory.h"
#include "strokes/sampler_kernels.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace relievo::sampler_detail {

/// Uninitialised storage for n values of a trivially copyable T. Blocks of a MiB or more are aligned to
/// 2 MiB and advised as transparent huge pages: the sampler touches its grids all over at once, and on
/// 4 KiB pages the page faults of a fresh 1024² grid can cost more than the sampling itself.
template <class T>
class ScratchArray {
  static_assert(std::is_trivially_copyable_v<T>);

 public:
  ScratchArray() = default;
  explicit ScratchArray(size_t n) : size_(n), capacity_(n) {
    constexpr size_t kHuge = size_t(2) << 20;
    size_t bytes = std::max<size_t>(n * sizeof(T), 1);
    void* block = nullptr;
    if (bytes >= kHuge / 2) {
      bytes = (bytes + kHuge - 1) / kHuge * kHuge;
      block = std::aligned_alloc(kHuge, bytes);
      advise_huge_pages(block, bytes);
    } else {
      block = std::malloc(bytes);
    }
    if (block == nullptr) throw std::bad_alloc();
    data_.reset(static_cast<T*>(block));
  }

  /// Makes room for n values, keeping the block (and its contents) when it is large enough already.
  void resize(size_t n) {
    if (n > capacity_) *this = ScratchArray(n);
    size_ = n;
  }

  T* data() { return data_.get(); }
  const T* data() const { return data_.get(); }
  T& operator[](size_t i) { return data_.get()[i]; }
  const T& operator[](size_t i) const { return data_.get()[i]; }
  size_t size() const { return size_; }
  void fill(const T& value) { std::fill(data(), data() + size_, value); }

 private:
  struct Free {
    void operator()(T* p) const { std::free(p); }
  };
  std::unique_ptr<T, Free> data_;
  size_t size_ = 0;
  size_t capacity_ = 0;
};

/// Whether any point (xs[k], ys[k]) lies closer than r to (x, y), over `rows` rows `row_stride` apart of
/// 4·blocks consecutive points each. Branch-free, four points at a time; absent points must hold far-away
/// coordinates (the grids' empty value).
inline bool any_closer(const float* xs, const float* ys, size_t rows, size_t row_stride, size_t blocks,
                       float x, float y, float r) {
#if defined(__SSE2__)
  const __m128 cx = _mm_set1_ps(x), cy = _mm_set1_ps(y), r2 = _mm_set1_ps(r * r);
  __m128 hit = _mm_setzero_ps();
  for (size_t row = 0; row < rows; ++row)
    for (size_t b = 0; b < blocks; ++b) {
      const size_t at = row * row_stride + 4 * b;
      const __m128 dx = _mm_sub_ps(_mm_loadu_ps(xs + at), cx);
      const __m128 dy = _mm_sub_ps(_mm_loadu_ps(ys + at), cy);
      hit = _mm_or_ps(hit, _mm_cmplt_ps(_mm_add_ps(_mm_mul_ps(dx, dx), _mm_mul_ps(dy, dy)), r2));
    }
  return _mm_movemask_ps(hit) != 0;
#else
  bool hit = false;
  for (size_t row = 0; row < rows; ++row)
    for (size_t i = 0; i < 4 * blocks; ++i) {
      const float dx = xs[row * row_stride + i] - x, dy = ys[row * row_stride + i] - y;
      hit |= dx * dx + dy * dy < r * r;
    }
  return hit;
#endif
}

// Clears pixels [x0, x1] of row y.
inline void clear_span(uint64_t* words, int width, int y, int x0, int x1) {
  if (x1 < x0) return;
  const size_t first = size_t(y) * size_t(width) + size_t(x0), last = first + size_t(x1 - x0);
  const size_t w0 = first >> 6, w1 = last >> 6;
  const uint64_t from = ~uint64_t(0) << (first & 63), to = ~uint64_t(0) >> (63 - (last & 63));
  if (w0 == w1) {
    words[w0] &= ~(from & to);
    return;
  }
  words[w0] &= ~from;
  for (size_t w = w0 + 1; w < w1; ++w) words[w] = 0;
  words[w1] &= ~to;
}

/// Clears the bits of the pixels whose centres lie inside the disk (x, y, r), in a bitmap of one bit per
/// pixel of a width×height image, row-major (pixel i is bit i % 64 of word i / 64). A row of the disk
/// spans the centres within sqrt(max(r² − dy², 0)) of x, dy the row centre's offset from y.
inline void clear_disk_bits(uint64_t* words, int width, int height, float x, float y, float r) {
  const int y0 = std::max(0, ceil_int(y - r - 0.5f));
  const int y1 = std::min(height - 1, floor_int(y + r - 0.5f));
  int row = y0;
#if defined(__SSE2__)
  // Four rows at a time (the last group may reach past y1): their spans' ends, then the bits row by row.
  // The same operations as the scalar loop, so the same pixels.
  const __m128 centre_x = _mm_set1_ps(x), centre_y = _mm_set1_ps(y), r2 = _mm_set1_ps(r * r);
  const __m128 half_pixel = _mm_set1_ps(0.5f), zero = _mm_setzero_ps();
  const __m128i first_column = _mm_setzero_si128(), last_column = _mm_set1_epi32(width - 1);
  alignas(16) int32_t starts[4], ends[4];
  for (; row <= y1; row += 4) {
    const __m128 row_centre =
        _mm_add_ps(_mm_cvtepi32_ps(_mm_add_epi32(_mm_set1_epi32(row), _mm_setr_epi32(0, 1, 2, 3))), half_pixel);
    const __m128 dy = _mm_sub_ps(row_centre, centre_y);
    const __m128 half = _mm_sqrt_ps(_mm_max_ps(_mm_sub_ps(r2, _mm_mul_ps(dy, dy)), zero));
    const __m128 left = _mm_sub_ps(_mm_sub_ps(centre_x, half), half_pixel);
    const __m128 right = _mm_sub_ps(_mm_add_ps(centre_x, half), half_pixel);
    // ⌈left⌉ and ⌊right⌋ from truncation, then clamped to the row.
    __m128i start = _mm_cvttps_epi32(left), end = _mm_cvttps_epi32(right);
    start = _mm_sub_epi32(start, _mm_castps_si128(_mm_cmplt_ps(_mm_cvtepi32_ps(start), left)));
    end = _mm_add_epi32(end, _mm_castps_si128(_mm_cmpgt_ps(_mm_cvtepi32_ps(end), right)));
    const __m128i below = _mm_cmplt_epi32(start, first_column), beyond = _mm_cmpgt_epi32(end, last_column);
    start = _mm_or_si128(_mm_and_si128(below, first_column), _mm_andnot_si128(below, start));
    end = _mm_or_si128(_mm_and_si128(beyond, last_column), _mm_andnot_si128(beyond, end));
    _mm_store_si128(reinterpret_cast<__m128i*>(starts), start);
    _mm_store_si128(reinterpret_cast<__m128i*>(ends), end);
    for (int i = 0, rows = std::min(4, y1 - row + 1); i < rows; ++i) clear_span(words, width, row + i, starts[i], ends[i]);
  }
#endif
  for (; row <= y1; ++row) {
    const float dy = float(row) + 0.5f - y;
    const float half = std::sqrt(std::max(r * r - dy * dy, 0.0f));
    clear_span(words, width, row, std::max(0, ceil_int(x - half - 0.5f)), std::min(width - 1, floor_int(x + half - 0.5f)));
  }
}

}  // namespace relievo::sampler_detail
