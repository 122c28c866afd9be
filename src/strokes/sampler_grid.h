// Internal to the Poisson sampler: scratch storage, its branch-free 4×4 distance screen and the spans of
// the disks its gap scan paints.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <new>
#include <type_traits>
#include <utility>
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

/// The rows [first, last] of a height-pixel image whose centres lie within r of y (none when last < first).
inline std::pair<int, int> disk_rows(float y, float r, int height) {
  return {std::max(0, ceil_int(y - r - 0.5f)), std::min(height - 1, floor_int(y + r - 0.5f))};
}

/// The pixel spans of rows row..row+3 of the disk (x, y, r): row row + i holds the pixel centres within
/// sqrt(max(r² − dy², 0)) of x, dy the row centre's offset from y, which are pixels [starts[i], ends[i]]
/// clamped to [0, width − 1] (none when ends[i] < starts[i]).
inline void disk_spans(int row, float x, float y, float r, int width, int32_t* starts, int32_t* ends) {
#if defined(__SSE2__)
  // The same operations as the scalar loop below, four rows at a time.
  const __m128 centre_x = _mm_set1_ps(x), centre_y = _mm_set1_ps(y), r2 = _mm_set1_ps(r * r);
  const __m128 half_pixel = _mm_set1_ps(0.5f), zero = _mm_setzero_ps();
  const __m128i first_column = _mm_setzero_si128(), last_column = _mm_set1_epi32(width - 1);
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
  _mm_storeu_si128(reinterpret_cast<__m128i*>(starts), start);
  _mm_storeu_si128(reinterpret_cast<__m128i*>(ends), end);
#else
  for (int i = 0; i < 4; ++i) {
    const float dy = float(row + i) + 0.5f - y;
    const float half = std::sqrt(std::max(r * r - dy * dy, 0.0f));
    starts[i] = std::max(0, ceil_int(x - half - 0.5f));
    ends[i] = std::min(width - 1, floor_int(x + half - 0.5f));
  }
#endif
}

}  // namespace relievo::sampler_detail
