#include "strokes/poisson_sampler.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <memory>
#include <numbers>
#include <string>

#include "core/error.h"
#include "core/report.h"
#include "core/rng.h"
#include "strokes/sampler_grid.h"


namespace relievo {

namespace {

using sampler_detail::any_closer;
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
// each) answers those queries instead. Every test is exact: the result is that of testing each candidate
// against all samples, in Bridson's order.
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
    // A parent gathers its neighbours from the fine grid up to this distance, from the coarse one beyond.
    fine_gather_limit_ = 3.5f * params.r_min + 1.0f;
    pad_ = int(std::ceil((std::max(2.0f * r_largest + 2.0f, fine_gather_limit_)) * inv_cell_)) + 3;
    screen_exact_ = 1.45f * cell_;
    grid_width_ = int(std::ceil(float(width_) * inv_cell_)) + 2 * pad_;
    grid_height_ = int(std::ceil(float(height_) * inv_cell_)) + 2 * pad_;
    const size_t cells = size_t(grid_width_) * size_t(grid_height_);
    grid_x_ = ScratchArray<float>(cells);
    grid_y_ = ScratchArray<float>(cells);
    grid_x_.fill(kEmpty);
    grid_y_.fill(kEmpty);
    fine_ = Stencil(cell_, std::max(r_largest, fine_gather_limit_), grid_width_);

    factor_ = std::clamp(int(std::ceil(r_largest / params.r_min)), 1, 8);
    if (factor_ > 1) {
      inv_coarse_cell_ = 1.0f / (cell_ * float(factor_));
      coarse_pad_ = int(std::ceil((3.0f * r_largest + 1.0f) * inv_coarse_cell_)) + 1;
      coarse_width_ = int(std::ceil(float(width_) * inv_coarse_cell_)) + 2 * coarse_pad_;
      const int coarse_height = int(std::ceil(float(height_) * inv_coarse_cell_)) + 2 * coarse_pad_;
      const size_t coarse_cells = size_t(coarse_width_) * size_t(coarse_height);
      coarse_count_ = ScratchArray<uint8_t>(coarse_cells);
      coarse_count_.fill(0);
      // f² fine cells hold at most f² samples; the slack absorbs rounding at the cell borders.
      coarse_capacity_ = size_t((factor_ + 1) * (factor_ + 1));
      coarse_points_ = ScratchArray<Point>(coarse_cells * coarse_capacity_);
      coarse_ = Stencil(cell_ * float(factor_), 3.0f * r_largest + 1.0f, coarse_width_);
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
        const float inside = params.r_max + slope * clamp_detail(d[x]);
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
    candidates_xyr_ = ScratchArray<float>(3 * size_t(params.k));
    // Samples within 3 r_largest + 1 of a parent: their r_min/2 disks are disjoint.
    const float span = 2.0f * (3.0f * r_largest + 1.0f) / params.r_min + 3.0f;
    near_capacity_ = std::min(bound + size_t(params.k), size_t(span * span)) + size_t(params.k) + 8;
    near_x_ = ScratchArray<float>(near_capacity_);
    near_y_ = ScratchArray<float>(near_capacity_);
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

  // A cheap, branch-free screen: whether a sample closer than r lies in the 4×4 fine cells around (x, y),
  // chosen on the side of the cell the point is nearer to, so the block holds every sample within 1.5 s.
  // A hit is a certain conflict; a miss is certain only for r <= 1.5 s.
  bool screen_conflict(float x, float y, float r) const {
    const float tx = x * inv_cell_, ty = y * inv_cell_;
    const size_t first = size_t(int(ty + 0.5f) - 2 + pad_) * size_t(grid_width_) + size_t(int(tx + 0.5f) - 2 + pad_);
    return any_closer(grid_x_.data() + first, grid_y_.data() + first, 4, size_t(grid_width_), 1, x, y, r);
  }

  // Accepts (x, y) when it lies on a samplable pixel and its own disk holds no sample. True if added.
  bool try_insert(float x, float y) {
    if (!(x > -float(border_) && y > -float(border_) && x < float(width_ + border_) && y < float(height_ + border_)))
      return false;
    const float r = radius_at(x, y);
    if (r <= 0.0f) return false;
    if (r <= screen_exact_ ? screen_conflict(x, y, r) : gather(x, y, r) > 0) return false;
    return insert(x, y, r);
  }

  // Adds a sample known to be conflict-free. False only if rounding put it in an occupied cell.
  bool insert(float x, float y, float r) {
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
    seeds_.push_back(Seed{{x, y}, r, clamp_detail(detail_.pixels[pixel])});
    return true;
  }

  // Collects into near_x_/near_y_ every sample closer than rho (<= 3 r_largest + 1) to (x, y), from the
  // cells that can hold one; returns how many.
  size_t gather(float x, float y, float rho) {
    const float rho2 = rho * rho;
    size_t n = 0;
    if (rho <= fine_gather_limit_ || factor_ == 1) {
      const size_t base = size_t(cell_index(x, y));
      const int* offsets = fine_.offsets.data();
      for (uint32_t j = 0, m = fine_.count(rho); j < m; ++j) {
        const size_t cell = base + size_t(ptrdiff_t(offsets[j]));
        const float qx = grid_x_[cell], qy = grid_y_[cell];
        near_x_[n] = qx;
        near_y_[n] = qy;
        n += size_t((qx - x) * (qx - x) + (qy - y) * (qy - y) < rho2);  // branch-free append
      }
      return n;
    }
    const size_t base = size_t(coarse_index(x, y));
    const int* offsets = coarse_.offsets.data();
    for (uint32_t j = 0, m = coarse_.count(rho); j < m; ++j) {
      const size_t cell = base + size_t(ptrdiff_t(offsets[j]));
      const Point* q = coarse_points_.data() + cell * coarse_capacity_;
      for (uint32_t i = 0, count = coarse_count_[cell]; i < count; ++i) {
        near_x_[n] = q[i].x;
        near_y_[n] = q[i].y;
        n += size_t((q[i].x - x) * (q[i].x - x) + (q[i].y - y) * (q[i].y - y) < rho2);
      }
    }
    return n;
  }

  void pad_near(size_t n) {
    for (size_t i = n; i < n + 4; ++i) near_x_[i] = near_y_[i] = kEmpty;
  }

  // Whether one of the first n gathered samples lies closer than r to (x, y); near_x_/near_y_ hold
  // kEmpty from n to the next multiple of 4.
  bool near_conflict(float x, float y, float r, size_t n) const {
    return any_closer(near_x_.data(), near_y_.data(), 1, 0, (n + 3) / 4, x, y, r);
  }

  // Bridson's loop: an active sample p throws k candidates into its annulus and retires. Every sample
  // that can conflict with a candidate c lies within 2 r' + max r(c) of p, so those are gathered once
  // per parent; each candidate, in order, is then tested against them (branch-free) and, if accepted,
  // joins them for its later siblings. The outcome is that of testing each candidate against the grid.
  void run_front() {
    const auto& directions = direction_table();
    const size_t k = size_t(params_.k);
    float* cx = candidates_xyr_.data();
    float* cy = cx + k;
    float* cr = cy + k;
    while (active_size_ > 0) {
      const size_t pick = rng_.below(uint32_t(active_size_));
      const uint32_t index = active_[pick];
      active_[pick] = active_[--active_size_];
      const float px = seeds_[index].position.x, py = seeds_[index].position.y;
      const float r = seeds_[index].radius;
      for (size_t t = 0; t < k; ++t) bits_[t] = rng_.next();
      candidates_ += k;
      float largest = 0.0f;
      for (size_t t = 0; t < k; ++t) {
        const uint32_t bits = bits_[t];
        const Point d = directions[bits >> (32 - kDirectionBits)];
        const float distance = r * (1.0f + float(bits & ((1u << 20) - 1)) * (1.0f / float(1u << 20)));
        cx[t] = px + d.x * distance;
        cy[t] = py + d.y * distance;
        cr[t] = radius_at(cx[t], cy[t]);
        largest = std::max(largest, cr[t]);
      }
      if (largest <= 0.0f) continue;
      if (largest <= screen_exact_) {
        // Small radii only (dense regions): the 4×4 screen is exact and cheaper than a gather. The
        // grid holds the siblings accepted before, so testing in order is testing one by one.
        for (size_t t = 0; t < k; ++t)
          if (cr[t] > 0.0f && !screen_conflict(cx[t], cy[t], cr[t])) insert(cx[t], cy[t], cr[t]);
        continue;
      }
      // Candidates lie less than 2r from p; the margin covers rounding.
      size_t n = gather(px, py, 2.0f * r + largest + 0.01f);
      pad_near(n);
      for (size_t t = 0; t < k; ++t) {
        if (cr[t] <= 0.0f || near_conflict(cx[t], cy[t], cr[t], n)) continue;
        if (insert(cx[t], cy[t], cr[t])) {
          near_x_[n] = cx[t];
          near_y_[n] = cy[t];
          pad_near(++n);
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
  ScratchArray<float> candidates_xyr_;  // its candidates: k x, k y, k r
  float fine_gather_limit_ = 0.0f;
  size_t near_capacity_ = 0;
  ScratchArray<float> near_x_, near_y_;  // the samples near the current parent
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
