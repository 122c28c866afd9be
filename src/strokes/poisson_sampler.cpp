#include "strokes/poisson_sampler.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <numbers>
#include <string>

#include "core/error.h"
#include "core/report.h"
#include "core/rng.h"
#include "strokes/sampler_grid.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace relievo {

namespace {

using sampler_detail::ScratchArray;
using sampler_detail::Stencil;

constexpr int kDirectionBits = 12;
constexpr float kEmpty = -1.0e7f;  // empty grid cells hold a position this far away: never a conflict
constexpr float kMaxRadiusRatio = 64.0f;  // grids and paddings grow with r_max / r_min

struct Point {
  float x, y;
};

// 4096 unit vectors: a candidate's angle is one table lookup instead of a sin/cos pair.
const std::array<Point, 1u << kDirectionBits>& direction_table() {
  static const auto table = [] {
    std::array<Point, 1u << kDirectionBits> t{};
    for (size_t i = 0; i < t.size(); ++i) {
      const double a = 2.0 * std::numbers::pi * (double(i) + 0.5) / double(t.size());
      t[i] = {float(std::cos(a)), float(std::sin(a))};
    }
    return t;
  }();
  return table;
}

void validate(const Image<float>& detail, const Image<uint8_t>& mask, const SamplerParams& p) {
  if (detail.width != mask.width || detail.height != mask.height)
    throw InputError("sample_poisson: detail is " + std::to_string(detail.width) + "x" +
                     std::to_string(detail.height) + " but mask is " + std::to_string(mask.width) + "x" +
                     std::to_string(mask.height));
  if (!(p.r_min > 0.0f) || !std::isfinite(p.r_min)) throw InputError("sample_poisson: r_min must be > 0");
  if (!(p.r_max >= p.r_min) || !std::isfinite(p.r_max))
    throw InputError("sample_poisson: r_max must be >= r_min");
  if (p.k < 1) throw InputError("sample_poisson: k must be >= 1");
  if (p.background_radius != 0.0f && (!(p.background_radius >= p.r_min) || !std::isfinite(p.background_radius)))
    throw InputError("sample_poisson: background_radius must be 0 (off) or >= r_min");
  if (std::max(p.r_max, p.background_radius) > kMaxRadiusRatio * p.r_min)
    throw InputError("sample_poisson: r_max and background_radius must be at most " +
                     std::to_string(int(kMaxRadiusRatio)) + " r_min");
}

// All state of one sampling run; buffers are sized once, so the loops never allocate.
//
// Two grids index the samples. The fine grid (cell s = r_min/√2, so at most one sample per cell) keeps
// x and y in separate arrays so that four neighbouring cells are one vector load. For large radii it
// would take hundreds of mostly empty probes, so a coarse grid of f×f fine cells (at most f² samples
// each) answers those queries instead.
class Sampler {
 public:
  Sampler(const Image<float>& detail, const Image<uint8_t>& mask, const SamplerParams& params)
      : detail_(detail), mask_(mask), params_(params), width_(detail.width), height_(detail.height),
        rng_(params.seed, 0x5eed) {
    const float r_largest = std::max(params.r_max, params.background_radius);
    cell_ = params.r_min / std::numbers::sqrt2_v<float>;
    inv_cell_ = 1.0f / cell_;
    // Candidates land up to 2 r_largest outside the canvas; the radius image and the grid are padded so
    // that they can be looked up there without bounds checks (the padding is not samplable).
    border_ = int(std::ceil(2.0f * r_largest)) + 2;
    pad_ = int(std::ceil((2.0f * r_largest + 2.0f) * inv_cell_)) + 3;
    screen_exact_ = 1.45f * cell_;
    grid_width_ = int(std::ceil(float(width_) * inv_cell_)) + 2 * pad_;
    grid_height_ = int(std::ceil(float(height_) * inv_cell_)) + 2 * pad_;
    const size_t cells = size_t(grid_width_) * size_t(grid_height_);
    grid_x_ = ScratchArray<float>(cells);
    grid_y_ = ScratchArray<float>(cells);
    grid_x_.fill(kEmpty);
    grid_y_.fill(kEmpty);
    fine_ = Stencil(cell_, r_largest, grid_width_);

    factor_ = std::clamp(int(std::ceil(r_largest / params.r_min)), 1, 8);
    coarse_from_ = factor_ > 1 ? 2.0f * params.r_min : std::numeric_limits<float>::infinity();
    if (factor_ > 1) {
      inv_coarse_cell_ = 1.0f / (cell_ * float(factor_));
      coarse_pad_ = int(std::ceil(r_largest * inv_coarse_cell_)) + 1;
      coarse_width_ = int(std::ceil(float(width_) * inv_coarse_cell_)) + 2 * coarse_pad_;
      const int coarse_height = int(std::ceil(float(height_) * inv_coarse_cell_)) + 2 * coarse_pad_;
      const size_t coarse_cells = size_t(coarse_width_) * size_t(coarse_height);
      coarse_count_ = ScratchArray<uint8_t>(coarse_cells);
      coarse_count_.fill(0);
      // f² fine cells hold at most f² samples; the slack absorbs rounding at the cell borders.
      coarse_capacity_ = size_t((factor_ + 1) * (factor_ + 1));
      coarse_points_ = ScratchArray<Point>(coarse_cells * coarse_capacity_);
      coarse_ = Stencil(cell_ * float(factor_), r_largest, coarse_width_);
    }

    padded_width_ = width_ + 2 * border_;
    radius_ = ScratchArray<float>(size_t(padded_width_) * size_t(height_ + 2 * border_));
    radius_.fill(-1.0f);
    for (int y = 0; y < height_; ++y) {
      float* row = radius_.data() + size_t(y + border_) * size_t(padded_width_) + size_t(border_);
      const float* d = detail.pixels.data() + size_t(y) * size_t(width_);
      const uint8_t* m = mask.pixels.data() + size_t(y) * size_t(width_);
      const float outside = params.background_radius > 0.0f ? params.background_radius : -1.0f;
      const float slope = params.r_min - params.r_max;
      for (int x = 0; x < width_; ++x) {  // sample_radius, written so that it vectorises
        const float inside = params.r_max + slope * std::min(std::max(d[x], 0.0f), 1.0f);
        row[x] = m[x] != 0 ? inside : outside;
      }
    }

    // One sample per fine cell bounds the count; the packing density 2/(√3 r_min²) estimates it.
    size_t samplable = params.background_radius > 0.0f ? mask.pixels.size() : 0;
    if (samplable == 0)
      for (const uint8_t m : mask.pixels) samplable += m != 0;
    const size_t bound = size_t(std::ceil(float(width_) * inv_cell_) * std::ceil(float(height_) * inv_cell_)) + 1;
    const double packing = double(samplable) * 1.16 / double(params.r_min * params.r_min) +
                           4.0 * double(width_ + height_) / double(params.r_min) + 16.0;
    seeds_.reserve(std::min(bound, size_t(packing)));
    active_ = ScratchArray<uint32_t>(bound);
    bits_ = ScratchArray<uint32_t>(size_t(params.k));
    passed_ = ScratchArray<Point>(size_t(params.k));
  }

  SampleResult run() {
    seed_first();
    if (params_.fill_gaps) fill_gaps();
    SampleResult result;
    result.report.samples = seeds_.size();
    result.report.candidates = candidates_;
    result.report.restarts = restarts_;
    result.seeds = std::move(seeds_);
    return result;
  }

 private:
  // r(x) at a position up to border_ px outside the canvas, <= 0 where sampling is not allowed.
  float radius_at(float x, float y) const {
    const float b = float(border_);  // shifted first, so truncation is floor
    return radius_[size_t(int(y + b)) * size_t(padded_width_) + size_t(int(x + b))];
  }
  int cell_index(float x, float y) const {
    return (int(y * inv_cell_) + pad_) * grid_width_ + int(x * inv_cell_) + pad_;
  }
  int coarse_index(float x, float y) const {
    return (int(y * inv_coarse_cell_) + coarse_pad_) * coarse_width_ + int(x * inv_coarse_cell_) + coarse_pad_;
  }

  // True when some sample lies closer than r to (x, y): the exact test, over every cell that can hold one.
  bool occupied(float x, float y, float r) const {
    const float r2 = r * r;
    if (r < coarse_from_) {
      const size_t base = size_t(cell_index(x, y));
      const int* offsets = fine_.offsets.data();
      for (uint32_t j = 0, n = fine_.count(r); j < n; ++j) {
        const size_t cell = base + size_t(ptrdiff_t(offsets[j]));
        const float dx = grid_x_[cell] - x, dy = grid_y_[cell] - y;
        if (dx * dx + dy * dy < r2) return true;
      }
      return false;
    }
    const size_t base = size_t(coarse_index(x, y));
    const size_t capacity = coarse_capacity_;
    const int* offsets = coarse_.offsets.data();
    for (uint32_t j = 0, n = coarse_.count(r); j < n; ++j) {
      const size_t cell = base + size_t(ptrdiff_t(offsets[j]));
      const Point* q = coarse_points_.data() + cell * capacity;
      for (uint32_t i = 0, m = coarse_count_[cell]; i < m; ++i) {
        const float dx = q[i].x - x, dy = q[i].y - y;
        if (dx * dx + dy * dy < r2) return true;
      }
    }
    return false;
  }

  // A cheap, branch-free screen: whether a sample closer than r lies in the 4×4 fine cells around (x, y),
  // chosen on the side of the cell the point is nearer to, so the block holds every sample within 1.5 s.
  // A hit is a certain conflict; a miss still needs occupied() unless r <= 1.5 s.
  bool screen_conflict(float x, float y, float r) const {
    const float tx = x * inv_cell_, ty = y * inv_cell_;
    const size_t first = size_t(int(ty + 0.5f) - 2 + pad_) * size_t(grid_width_) + size_t(int(tx + 0.5f) - 2 + pad_);
    const size_t stride = size_t(grid_width_);
#if defined(__SSE2__)
    const __m128 cx = _mm_set1_ps(x), cy = _mm_set1_ps(y), r2 = _mm_set1_ps(r * r);
    __m128 hit = _mm_setzero_ps();
    for (size_t row = 0; row < 4; ++row) {
      const size_t at = first + row * stride;
      const __m128 dx = _mm_sub_ps(_mm_loadu_ps(grid_x_.data() + at), cx);
      const __m128 dy = _mm_sub_ps(_mm_loadu_ps(grid_y_.data() + at), cy);
      hit = _mm_or_ps(hit, _mm_cmplt_ps(_mm_add_ps(_mm_mul_ps(dx, dx), _mm_mul_ps(dy, dy)), r2));
    }
    return _mm_movemask_ps(hit) != 0;
#else
    const float r2 = r * r;
    bool hit = false;
    for (size_t row = 0; row < 4; ++row)
      for (size_t col = 0; col < 4; ++col) {
        const size_t at = first + row * stride + col;
        const float dx = grid_x_[at] - x, dy = grid_y_[at] - y;
        hit |= dx * dx + dy * dy < r2;
      }
    return hit;
#endif
  }

  // Accepts (x, y) when it lies on a samplable pixel and its own disk holds no sample. True if added.
  bool try_insert(float x, float y) {
    if (!(x > -float(border_) && y > -float(border_) && x < float(width_ + border_) && y < float(height_ + border_)))
      return false;
    const float r = radius_at(x, y);
    if (r <= 0.0f) return false;
    if (r <= screen_exact_ ? screen_conflict(x, y, r) : occupied(x, y, r)) return false;
    const size_t cell = size_t(cell_index(x, y));
    if (grid_x_[cell] != kEmpty) return false;  // only under rounding: keep one sample per fine cell
    size_t coarse = 0;
    if (factor_ > 1) {
      coarse = size_t(coarse_index(x, y));
      if (coarse_count_[coarse] == coarse_capacity_) return false;  // cannot happen; never overflow
    }
    grid_x_[cell] = x;
    grid_y_[cell] = y;
    if (factor_ > 1) coarse_points_[coarse * coarse_capacity_ + coarse_count_[coarse]++] = {x, y};
    active_[active_size_++] = uint32_t(seeds_.size());
    const size_t pixel = size_t(int(y)) * size_t(width_) + size_t(int(x));
    seeds_.push_back(Seed{{x, y}, r, std::clamp(detail_.pixels[pixel], 0.0f, 1.0f)});
    return true;
  }

  // Bridson's loop: an active sample throws k candidates into its annulus and retires. The candidates
  // are screened first (screen_conflict, branch-free, against the grid as it was); the survivors then
  // take the exact test in order, which also sees the siblings accepted before them, so the outcome is
  // that of testing the k candidates one by one.
  void run_front() {
    const auto& directions = direction_table();
    const size_t k = size_t(params_.k);
    while (active_size_ > 0) {
      const size_t pick = rng_.below(uint32_t(active_size_));
      const uint32_t index = active_[pick];
      active_[pick] = active_[--active_size_];
      const float px = seeds_[index].position.x, py = seeds_[index].position.y;
      const float r = seeds_[index].radius;
      for (size_t t = 0; t < k; ++t) bits_[t] = rng_.next();
      size_t passed = 0;
      for (size_t t = 0; t < k; ++t) {
        const uint32_t bits = bits_[t];
        const Point d = directions[bits >> (32 - kDirectionBits)];
        const float distance = r * (1.0f + float(bits & ((1u << 20) - 1)) * (1.0f / float(1u << 20)));
        const float x = px + d.x * distance, y = py + d.y * distance;
        const float rc = radius_at(x, y);
        passed_[passed] = {x, y};
        passed += size_t((rc > 0.0f) & !screen_conflict(x, y, rc));
      }
      for (size_t i = 0; i < passed; ++i) try_insert(passed_[i].x, passed_[i].y);
      candidates_ += k;
    }
  }

  void seed_first() {
    for (int attempt = 0; attempt < 64; ++attempt) {
      const float x = rng_.uniform() * float(width_), y = rng_.uniform() * float(height_);
      if (try_insert(x, y)) {
        ++restarts_;
        run_front();
        return;
      }
    }
    if (params_.fill_gaps) return;  // the scan finds a start
    for (size_t i = 0; i < mask_.pixels.size(); ++i)
      if (try_insert(float(i % size_t(width_)) + 0.5f, float(i / size_t(width_)) + 0.5f)) {
        ++restarts_;
        run_front();
        return;
      }
  }

  // Clears `open_` over the pixels whose centres lie inside the seed's disk.
  void paint(const Seed& s) {
    const float r = s.radius;
    const int y0 = std::max(0, int(std::ceil(s.position.y - r - 0.5f)));
    const int y1 = std::min(height_ - 1, int(std::floor(s.position.y + r - 0.5f)));
    for (int y = y0; y <= y1; ++y) {
      const float dy = float(y) + 0.5f - s.position.y;
      const float half = std::sqrt(std::max(r * r - dy * dy, 0.0f));
      const int x0 = std::max(0, int(std::ceil(s.position.x - half - 0.5f)));
      const int x1 = std::min(width_ - 1, int(std::floor(s.position.x + half - 0.5f)));
      if (x1 >= x0) std::memset(open_.data() + size_t(y) * size_t(width_) + size_t(x0), 0, size_t(x1 - x0 + 1));
    }
  }

  // Raster scan for samplable pixels no disk covers; a new front starts at each one whose own disk is
  // empty. Disconnected regions and thin parts the annulus jumped over get their samples here.
  void fill_gaps() {
    open_ = ScratchArray<uint8_t>(mask_.pixels.size());
    if (params_.background_radius > 0.0f)
      open_.fill(1);
    else
      for (size_t i = 0; i < open_.size(); ++i) open_[i] = mask_.pixels[i] != 0;
    size_t painted = 0;
    const auto paint_new = [&] {
      for (; painted < seeds_.size(); ++painted) paint(seeds_[painted]);
    };
    paint_new();
    const uint8_t* begin = open_.data();
    const uint8_t* end = begin + open_.size();
    for (const uint8_t* at = begin; at < end; ++at) {
      at = static_cast<const uint8_t*>(std::memchr(at, 1, size_t(end - at)));
      if (at == nullptr) break;
      const size_t i = size_t(at - begin);
      const float x = float(i % size_t(width_)) + rng_.uniform(0.25f, 0.75f);
      const float y = float(i / size_t(width_)) + rng_.uniform(0.25f, 0.75f);
      open_[i] = 0;
      if (try_insert(x, y)) {
        ++restarts_;
        run_front();
        paint_new();
      }
    }
  }

  const Image<float>& detail_;
  const Image<uint8_t>& mask_;
  const SamplerParams& params_;
  int width_, height_;
  Rng rng_;
  float cell_ = 1.0f, inv_cell_ = 1.0f;
  int border_ = 0, padded_width_ = 0;
  ScratchArray<float> radius_;  // r(x) per pixel with border_ px of padding, <= 0 where not samplable
  int pad_ = 0, grid_width_ = 0, grid_height_ = 0;
  float screen_exact_ = 0.0f;   // screen_conflict is exact up to this radius
  ScratchArray<float> grid_x_, grid_y_;  // fine grid: the cell's sample, kEmpty when none
  Stencil fine_;
  int factor_ = 1;            // coarse cell = factor_ × factor_ fine cells
  float coarse_from_ = 0.0f;  // radii from this size on query the coarse grid
  float inv_coarse_cell_ = 1.0f;
  int coarse_pad_ = 0, coarse_width_ = 0;
  ScratchArray<uint8_t> coarse_count_;
  size_t coarse_capacity_ = 0;
  ScratchArray<Point> coarse_points_;  // coarse_capacity_ slots per coarse cell, the first count in use
  Stencil coarse_;
  ScratchArray<uint8_t> open_;  // fill_gaps: 1 = samplable and not yet inside a disk
  std::vector<Seed> seeds_;
  ScratchArray<uint32_t> active_;
  size_t active_size_ = 0;
  ScratchArray<uint32_t> bits_;  // one parent's k random words
  ScratchArray<Point> passed_;   // its candidates that passed the screen
  size_t candidates_ = 0, restarts_ = 0;
};

}  // namespace

SampleResult sample_poisson(const Image<float>& detail, const Image<uint8_t>& mask, const SamplerParams& params) {
  Stopwatch clock;
  validate(detail, mask, params);
  if (detail.empty()) return {};
  Sampler sampler(detail, mask, params);
  SampleResult result = sampler.run();
  result.report.ms = clock.elapsed_ms();
  return result;
}

}  // namespace relievo
