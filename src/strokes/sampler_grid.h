// Internal to the Poisson sampler: scratch storage and its branch-free 4×4 distance screen.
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

}  // namespace relievo::sampler_detail
