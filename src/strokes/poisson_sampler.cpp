#include "strokes/poisson_sampler.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <numbers>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/report.h"
#include "core/rng.h"
#include "strokes/sampler_grid.h"
#include "strokes/sampler_kernels.h"

namespace relievo {

namespace {

using sampler_detail::ceil_int;
using sampler_detail::floor_int;
using sampler_detail::kLanes;
using sampler_detail::nonzero_bits;
using sampler_detail::ScratchArray;
using sampler_detail::survivors;

constexpr int kDirectionBits = 12;
constexpr float kEmpty = -1.0e7f;         // empty grid slots hold a position this far away: never a conflict
constexpr float kMaxRadiusRatio = 64.0f;  // grids and paddings grow with r_max / r_min
constexpr size_t kCopyBlock = 8;          // floats copied at a time from a fine-grid row

// 4096 unit vectors (x then y): a candidate's angle is one table lookup instead of a sin/cos pair.
struct DirectionTable {
  std::array<float, 1u << kDirectionBits> x{}, y{};
};
const DirectionTable& direction_table() {
  static const DirectionTable table = [] {
    DirectionTable t;
    for (size_t i = 0; i < t.x.size(); ++i) {
      const double a = 2.0 * std::numbers::pi * (double(i) + 0.5) / double(t.x.size());
      t.x[i] = float(std::cos(a));
      t.y[i] = float(std::sin(a));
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
  if (p.background_radius != 0.0f &&
      (!(p.background_radius >= p.r_min) || !std::isfinite(p.background_radius)))
    throw InputError("sample_poisson: background_radius must be 0 (off) or >= r_min");
  if (std::max(p.r_max, p.background_radius) > kMaxRadiusRatio * p.r_min)
    throw InputError("sample_poisson: r_max and background_radius must be at most " +
                     std::to_string(int(kMaxRadiusRatio)) + " r_min");
}

// A coarse grid cell: the first kSlots samples that fell into it (its count is kept apart; a count above
// kSlots means it overflowed, and its samples are then read from the fine grid). Half a cache line: most
// cells of the grid a throw reads hold no sample or one.
struct CoarseCell {
  static constexpr uint32_t kSlots = 4;
  float x[kSlots], y[kSlots];
};
static_assert(sizeof(CoarseCell) == 32);

// An active sample: what a throw needs of its parent, kept in the active list itself.
struct ActiveSample {
  float x, y, radius;
};

// The scratch memory of a run, kept per thread between runs: a fresh 1024² grid costs as much in page
// faults as the sampling itself, so the same thread reuses the blocks of its previous call instead
// (about 4 bytes per canvas pixel each for the radius image and the fine grid, 1 for the coarse grid).
struct Workspace {
  ScratchArray<float> radius, grid_x, grid_y, near_x, near_y, candidates;
  ScratchArray<CoarseCell> coarse;
  ScratchArray<uint8_t> coarse_count;
  ScratchArray<uint64_t> open;
  ScratchArray<ActiveSample> active;
  ScratchArray<int32_t> hits;
  std::vector<Seed> seeds;
};
Workspace& workspace() {
  thread_local Workspace w;
  return w;
}

// All state of one sampling run; buffers are sized once, so the loops never allocate.
//
// Two grids index the samples. The fine grid (cell s = r_min/√2, so at most one sample per cell) keeps
// x and y in separate arrays. For large query radii it would take hundreds of mostly empty probes, so a
// coarse grid of f×f fine cells answers those instead. Every test is exact: the result is that of testing
// each candidate against all samples, in Bridson's order.
class Sampler {
 public:
  Sampler(const Image<float>& detail, const Image<uint8_t>& mask, const SamplerParams& params, Workspace& w)
      : detail_(detail),
        mask_(mask),
        params_(params),
        width_(detail.width),
        height_(detail.height),
        rng_(params.seed, 0x5eed),
        w_(w) {
    const float r_largest = std::max(params.r_max, params.background_radius);
    cell_ = params.r_min / std::numbers::sqrt2_v<float>;
    inv_cell_ = 1.0f / cell_;
    // Candidates land up to 2 r_largest outside the canvas; the radius image and the grids are padded so
    // that they can be looked up there without bounds checks (the padding is not samplable). Queries
    // reach 3 r_largest + 0.01 from a sample.
    border_ = int(std::ceil(2.0f * r_largest)) + 2;
    const float reach = 3.0f * r_largest + 1.0f;
    fine_collect_limit_ = 2.5f * params.r_min + 1.0f;
    screen_exact_ = 1.45f * cell_;
    occupancy_check_below_ = params.r_min * 1.001f;
    pad_ = int(std::ceil(reach * inv_cell_)) + 2;
    grid_width_ = int(std::ceil(float(width_) * inv_cell_)) + 2 * pad_;
    const int grid_height = int(std::ceil(float(height_) * inv_cell_)) + 2 * pad_;
    const size_t cells = size_t(grid_width_) * size_t(grid_height);
    w_.grid_x.resize(cells + kCopyBlock);
    w_.grid_y.resize(cells + kCopyBlock);
    w_.grid_x.fill(kEmpty);
    w_.grid_y.fill(kEmpty);

    factor_ = std::clamp(int(std::ceil(r_largest / params.r_min)), 1, 8);
    if (factor_ > 1) {
      coarse_cell_ = cell_ * float(factor_);
      inv_coarse_cell_ = 1.0f / coarse_cell_;
      coarse_pad_ = int(std::ceil(reach * inv_coarse_cell_)) + 2;
      coarse_width_ = int(std::ceil(float(width_) * inv_coarse_cell_)) + 2 * coarse_pad_;
      const int coarse_height = int(std::ceil(float(height_) * inv_coarse_cell_)) + 2 * coarse_pad_;
      // Slots at and past a cell's count are never read, so only the counts need clearing.
      w_.coarse.resize(size_t(coarse_width_) * size_t(coarse_height));
      w_.coarse_count.resize(w_.coarse.size());
      w_.coarse_count.fill(0);
    }

    padded_width_ = width_ + 2 * border_;
    w_.radius.resize(size_t(padded_width_) * size_t(height_ + 2 * border_));
    const float outside = params.background_radius > 0.0f ? params.background_radius : -1.0f;
    for (int y = -border_; y < height_ + border_; ++y) {
      float* row = w_.radius.data() + size_t(y + border_) * size_t(padded_width_);
      if (y < 0 || y >= height_) {
        std::fill(row, row + padded_width_, -1.0f);
        continue;
      }
      std::fill(row, row + border_, -1.0f);
      std::fill(row + border_ + width_, row + padded_width_, -1.0f);
      sampler_detail::fill_radius_row(row + border_, detail.pixels.data() + size_t(y) * size_t(width_),
                                      mask.pixels.data() + size_t(y) * size_t(width_), size_t(width_),
                                      params.r_max, params.r_min - params.r_max, outside);
    }

    // One sample per fine cell bounds the count.
    const size_t bound =
        size_t(std::ceil(float(width_) * inv_cell_) * std::ceil(float(height_) * inv_cell_)) + 1;
    w_.seeds.clear();
    w_.active.resize(bound);
    candidate_stride_ = (size_t(params.k) + kLanes - 1) / kLanes * kLanes;
    w_.candidates.resize(4 * candidate_stride_);
    w_.candidates.fill(0.0f);
    w_.hits.resize(kLanes);
    // collect() copies at most the fine cells of the box around a disk of radius `reach` grown by two
    // coarse cells (and a coarse cell's slots past its count); a throw's accepted candidates join them.
    const float span = 2.0f * (reach + 2.0f * cell_ * float(factor_)) * inv_cell_ + 4.0f;
    const size_t near_capacity =
        std::min(cells, size_t(span * span)) + candidate_stride_ + CoarseCell::kSlots + kCopyBlock;
    w_.near_x.resize(near_capacity);
    w_.near_y.resize(near_capacity);
  }

  SampleResult run() {
    seed_first();
    if (params_.fill_gaps) fill_gaps();
    SampleResult result;
    result.report.samples = w_.seeds.size();
    result.report.candidates = candidates_;
    result.report.restarts = restarts_;
    result.seeds.assign(w_.seeds.begin(), w_.seeds.end());
    for (Seed& s : result.seeds)
      s.detail = clamp_detail(
          detail_.pixels[size_t(int(s.position.y)) * size_t(width_) + size_t(int(s.position.x))]);
    return result;
  }

 private:
  // r(x) at a position up to border_ px outside the canvas, <= 0 where sampling is not allowed.
  float radius_at(float x, float y) const {
    return w_.radius[size_t(floor_int(y) + border_) * size_t(padded_width_) + size_t(floor_int(x) + border_)];
  }

  // Samples lie on the canvas (x, y >= 0), where truncation is floor.
  size_t fine_index(float x, float y) const {
    return size_t(int(y * inv_cell_) + pad_) * size_t(grid_width_) + size_t(int(x * inv_cell_) + pad_);
  }
  size_t coarse_index(float x, float y) const {
    return size_t(int(y * inv_coarse_cell_) + coarse_pad_) * size_t(coarse_width_) +
           size_t(int(x * inv_coarse_cell_) + coarse_pad_);
  }

  // Whether a sample closer than r lies in the 4×4 fine cells around (x, y), chosen on the side of the
  // cell the point is nearer to, so the block holds every sample within 1.5 s. A hit is a certain
  // conflict; a miss is certain only for r <= 1.5 s.
  bool screen_conflict(float x, float y, float r) const {
    const float tx = x * inv_cell_, ty = y * inv_cell_;
    const size_t first =
        size_t(int(ty + 0.5f) - 2 + pad_) * size_t(grid_width_) + size_t(int(tx + 0.5f) - 2 + pad_);
    return sampler_detail::any_closer(w_.grid_x.data() + first, w_.grid_y.data() + first, 4,
                                      size_t(grid_width_), 1, x, y, r);
  }

  // Accepts (x, y) when it lies on a samplable pixel and its own disk holds no sample. True if added.
  bool try_insert(float x, float y) {
    if (!(x > -float(border_) && y > -float(border_) && x < float(width_ + border_) &&
          y < float(height_ + border_)))
      return false;
    const float r = radius_at(x, y);
    if (r <= 0.0f) return false;
    const size_t n = collect(x, y, r);
    for (size_t i = 0; i < n; ++i) {
      const float dx = w_.near_x[i] - x, dy = w_.near_y[i] - y;
      if (dx * dx + dy * dy < r * r) return false;
    }
    return insert(x, y, r);
  }

  // Adds a sample known to be conflict-free. False only if rounding put it in an occupied cell.
  bool insert(float x, float y, float r) {
    const size_t cell = fine_index(x, y);
    // Two samples in one cell lie less than its diagonal (r_min, up to rounding) apart, so where r is
    // larger the conflict test has ruled that out already; at r_min itself rounding might not.
    if (r < occupancy_check_below_ && w_.grid_x[cell] != kEmpty) return false;
    w_.grid_x[cell] = x;
    w_.grid_y[cell] = y;
    if (factor_ > 1) {
      const size_t at = coarse_index(x, y);
      uint8_t& count = w_.coarse_count[at];
      if (count < CoarseCell::kSlots) {
        w_.coarse[at].x[count] = x;
        w_.coarse[at].y[count] = y;
      }
      count += count <= CoarseCell::kSlots;  // saturates at kSlots + 1 = overflowed
    }
    w_.active[active_size_++] = ActiveSample{x, y, r};
    w_.seeds.push_back(Seed{{x, y}, r, 0.0f});  // detail: filled in at the end, off the critical path
    return true;
  }

  // Copies the fine-grid cells [col0, col1] of a row whole (empty cells hold far-away points), in blocks
  // of kCopyBlock: both the grid and near_x/near_y have that much slack past their ends.
  size_t copy_fine_row(int row, int col0, int col1, size_t n) const {
    const size_t base = size_t(row + pad_) * size_t(grid_width_) + size_t(pad_) + size_t(col0);
    const size_t count = size_t(col1 - col0 + 1);
    const float* xs = w_.grid_x.data() + base;
    const float* ys = w_.grid_y.data() + base;
    float* near_x = w_.near_x.data() + n;
    float* near_y = w_.near_y.data() + n;
    for (size_t i = 0; i < count; i += kCopyBlock) {
      std::memcpy(near_x + i, xs + i, kCopyBlock * sizeof(float));
      std::memcpy(near_y + i, ys + i, kCopyBlock * sizeof(float));
    }
    return n + count;
  }

  // Fills near_x/near_y with every sample closer than rho to (x, y), among others, and returns the count:
  // the contents of the grid cells of the disk's bounding box, fine cells up to fine_collect_limit_
  // (empty ones give far-away points), coarse ones beyond. The box holds a few more points than the disk,
  // but its rows all have the same length, which the branch predictor learns: over the disk's rows of
  // varying length the loop exits mispredicted and cost more than the extra tests. The conflict tests
  // filter exactly; filtering here as well would cost a test per point for a few fewer.
  size_t collect(float x, float y, float rho) {
    if (factor_ == 1 || rho <= fine_collect_limit_) {
      const int row0 = floor_int((y - rho) * inv_cell_), row1 = floor_int((y + rho) * inv_cell_);
      const int col0 = floor_int((x - rho) * inv_cell_), col1 = floor_int((x + rho) * inv_cell_);
      size_t n = 0;
      for (int row = row0; row <= row1; ++row) n = copy_fine_row(row, col0, col1, n);
      return n;
    }
    const int row0 = floor_int((y - rho) * inv_coarse_cell_), row1 = floor_int((y + rho) * inv_coarse_cell_);
    const int col0 = floor_int((x - rho) * inv_coarse_cell_), col1 = floor_int((x + rho) * inv_coarse_cell_);
    float* __restrict near_x = w_.near_x.data();
    float* __restrict near_y = w_.near_y.data();
    size_t n = 0;
    for (int row = row0; row <= row1; ++row) {
      const size_t base = size_t(row + coarse_pad_) * size_t(coarse_width_) + size_t(coarse_pad_);
      const CoarseCell* __restrict cells = w_.coarse.data() + base;
      const uint8_t* __restrict counts = w_.coarse_count.data() + base;
      for (int col = col0; col <= col1; ++col) {
        const uint32_t count = counts[col];
        if (count > CoarseCell::kSlots) [[unlikely]] {  // overflowed: its f×f fine cells hold its samples
          for (int sub = 0; sub < factor_; ++sub)
            n = copy_fine_row(row * factor_ + sub, col * factor_, col * factor_ + factor_ - 1, n);
          continue;
        }
        // All slots, in use or not (a fixed-size copy); only the first `count` are kept.
        std::memcpy(near_x + n, cells[col].x, sizeof(cells[col].x));
        std::memcpy(near_y + n, cells[col].y, sizeof(cells[col].y));
        n += count;
      }
    }
    return n;
  }

  // Bridson's loop: an active sample p throws k candidates into its annulus and retires. Every sample
  // that can conflict with a candidate c lies within 2 r' + max r(c) of p, so those are collected once
  // per parent; the candidates are then tested against them kLanes at a time, vectorised over the
  // candidates, and the few that survive are checked in order against the siblings accepted before them.
  // The outcome is that of testing each candidate, in order, against all samples.
  void run_front() {
    const DirectionTable& directions = direction_table();
    const size_t k = size_t(params_.k);
    float* cx = w_.candidates.data();
    float* cy = cx + candidate_stride_;
    float* cr = cy + candidate_stride_;
    float* cr2 = cr + candidate_stride_;
    const sampler_detail::RadiusImage radius{w_.radius.data(), padded_width_, border_};
    while (active_size_ > 0) {
      const size_t pick = rng_.below(uint32_t(active_size_));
      const ActiveSample parent = w_.active[pick];
      w_.active[pick] = w_.active[--active_size_];
      const float px = parent.x, py = parent.y, r = parent.radius;
      candidates_ += k;
      const float largest =
          sampler_detail::throw_candidates({px, py, r, rng_.next()}, radius, directions.x.data(),
                                           directions.y.data(), candidate_stride_, cx, cy, cr, cr2);
      if (largest <= 0.0f) continue;
      if (largest <= screen_exact_) {
        // Small radii only (dense regions): the 4×4 screen is exact and cheaper than collecting. The grid
        // holds the siblings accepted before, so testing in order is testing one by one.
        for (size_t t = 0; t < k; ++t)
          if (cr[t] > 0.0f && !screen_conflict(cx[t], cy[t], cr[t])) insert(cx[t], cy[t], cr[t]);
        continue;
      }
      // Candidates lie less than 2r from p; the margin covers rounding.
      size_t n = collect(px, py, 2.0f * r + largest + 0.01f);
      for (size_t first = 0; first < k; first += kLanes) {
        sampler_detail::conflict_lanes(cx + first, cy + first, cr2 + first, w_.near_x.data(),
                                       w_.near_y.data(), n, w_.hits.data());
        const size_t siblings = n;  // candidates accepted from here on
        const size_t lanes = std::min(kLanes, k - first);
        uint32_t open = survivors(w_.hits.data(), cr + first);
        if (lanes < kLanes) open &= (1u << lanes) - 1u;
        for (; open != 0; open &= open - 1u) {
          const size_t t = first + size_t(std::countr_zero(open));
          bool clash = false;
          for (size_t j = siblings; j < n; ++j) {
            const float dx = w_.near_x[j] - cx[t], dy = w_.near_y[j] - cy[t];
            clash |= dx * dx + dy * dy < cr2[t];
          }
          if (!clash && insert(cx[t], cy[t], cr[t])) {
            w_.near_x[n] = cx[t];
            w_.near_y[n] = cy[t];
            ++n;
          }
        }
      }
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

  // Clears the bits of `open` of the pixels whose centres lie inside the seed's disk.
  void paint(const Seed& s) {
    const float r = s.radius;
    const int y0 = std::max(0, ceil_int(s.position.y - r - 0.5f));
    const int y1 = std::min(height_ - 1, floor_int(s.position.y + r - 0.5f));
    uint64_t* words = w_.open.data();
    for (int y = y0; y <= y1; ++y) {
      const float dy = float(y) + 0.5f - s.position.y;
      const float half = std::sqrt(std::max(r * r - dy * dy, 0.0f));
      const int x0 = std::max(0, ceil_int(s.position.x - half - 0.5f));
      const int x1 = std::min(width_ - 1, floor_int(s.position.x + half - 0.5f));
      if (x1 < x0) continue;
      const size_t first = size_t(y) * size_t(width_) + size_t(x0), last = first + size_t(x1 - x0);
      const size_t w0 = first >> 6, w1 = last >> 6;
      const uint64_t from = ~uint64_t(0) << (first & 63), to = ~uint64_t(0) >> (63 - (last & 63));
      if (w0 == w1) {
        words[w0] &= ~(from & to);
        continue;
      }
      words[w0] &= ~from;
      for (size_t w = w0 + 1; w < w1; ++w) words[w] = 0;
      words[w1] &= ~to;
    }
  }

  // Raster scan for samplable pixels no disk covers; a new front starts at each one whose own disk is
  // empty. Disconnected regions and thin parts the annulus jumped over get their samples here. `open`
  // holds one bit per pixel, so that the paint stays in cache.
  void fill_gaps() {
    const size_t pixels = mask_.pixels.size(), word_count = (pixels + 63) / 64;
    w_.open.resize(word_count);
    uint64_t* words = w_.open.data();
    const uint8_t* mask = mask_.pixels.data();
    const bool everywhere = params_.background_radius > 0.0f;
    for (size_t w = 0; w < word_count; ++w)
      words[w] =
          everywhere ? ~uint64_t(0) : nonzero_bits(mask + 64 * w, std::min<size_t>(64, pixels - 64 * w));
    if (pixels % 64 != 0) words[word_count - 1] &= ~uint64_t(0) >> (64 - pixels % 64);
    size_t painted = 0;
    const auto paint_new = [&] {
      for (; painted < w_.seeds.size(); ++painted) paint(w_.seeds[painted]);
    };
    paint_new();
    for (size_t w = 0; w < word_count; ++w)
      while (words[w] != 0) {  // painting may clear later bits of this word
        const size_t i = w * 64 + size_t(std::countr_zero(words[w]));
        words[w] &= words[w] - 1;
        const float x = float(i % size_t(width_)) + rng_.uniform(0.25f, 0.75f);
        const float y = float(i / size_t(width_)) + rng_.uniform(0.25f, 0.75f);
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
  Workspace& w_;
  float cell_ = 1.0f, inv_cell_ = 1.0f;
  int border_ = 0, padded_width_ = 0;   // of the radius image w_.radius
  int pad_ = 0, grid_width_ = 0;        // of the fine grid w_.grid_x, w_.grid_y
  float fine_collect_limit_ = 0.0f;     // collect() reads the fine grid up to this radius, the coarse beyond
  float screen_exact_ = 0.0f;           // screen_conflict is exact up to this radius
  float occupancy_check_below_ = 0.0f;  // insert() checks the fine cell for samples of smaller radius
  int factor_ = 1;                      // coarse cell = factor_ × factor_ fine cells
  float coarse_cell_ = 1.0f, inv_coarse_cell_ = 1.0f;
  int coarse_pad_ = 0, coarse_width_ = 0;
  size_t active_size_ = 0;
  size_t candidate_stride_ = 0;  // candidate slots per array (k rounded up to kLanes)
  size_t candidates_ = 0, restarts_ = 0;
};

}  // namespace

void release_sampler_scratch() {
  workspace() = Workspace();
}

SampleResult sample_poisson(const Image<float>& detail, const Image<uint8_t>& mask,
                            const SamplerParams& params) {
  Stopwatch clock;
  validate(detail, mask, params);
  if (detail.empty()) return {};
  Sampler sampler(detail, mask, params, workspace());
  SampleResult result = sampler.run();
  result.report.ms = clock.elapsed_ms();
  return result;
}

}  // namespace relievo
