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

// Algorithm: Bridson's active list over a background grid of cell s = r_min/√2 (so a cell holds at most
// one sample). The list is kept per tile of 2^t × 2^t grid cells, t = sampler_detail::tile_shift(s)
// (about 96 px; a sample belongs to the tile of its cell (⌊x/s⌋, ⌊y/s⌋)): parents are drawn from one
// tile's list until it is empty, then from the first tile in raster order with active samples, so that
// the front works in cache. A uniformly random active sample p of that tile, with radius r' = r(p),
// throws k candidates c, uniform in angle and in distance over the annulus [r', 2r'], then leaves the
// list. A candidate is accepted when it lies on a samplable pixel and no sample q has |c − q| < r(c)
// (and, against float rounding, its fine cell (⌊x/s⌋, ⌊y/s⌋) is free). The samples searched are those
// of the grid cells a disk of radius 2r' + max r(c) around p overlaps (the dissertation's
// ⌈r'/(r_min/√2)⌉ + 1 cells, tightened to the exact set); the check uses the candidate's own radius, not
// r', which is what makes the spacing guarantee hold where the radius varies. When the front dies out,
// a raster scan looks for samplable pixels that no seed's disk (radius r(q)) covers and starts a new
// front from a point jittered inside each one whose own disk is empty: every connected region gets
// samples, whatever its shape.
//
// Random stream (all from Rng(seed, 0x5eed)): the first sample tries up to 64 points (uniform() · W,
// uniform() · H); each throw takes below(n), n the size of the tile's list, for the parent (whose slot
// the list's last sample then takes), then next() as its key, and candidate t (t = 0..k−1) is at angle
// 2π(⌊h / 2^20⌋ + ½)/4096 and distance r'(1 + (h mod 2^20)/2^20) with h =
// sampler_detail::candidate_bits(key, t); the gap scan jitters x, then y, by uniform(0.25, 0.75).
//
// Cost: per parent, one pass over the grid cells near it (on the fine grid or one of two coarser levels,
// whichever suits the radius) and k candidate tests vectorised over the candidates (AVX-512, AVX2 or
// SSE2, chosen at run time); no allocation inside the loops. The scratch memory stays with the calling
// thread for its next call.

namespace {

using sampler_detail::ceil_int;
using sampler_detail::floor_int;
using sampler_detail::kLanes;
using sampler_detail::ScratchArray;

constexpr int kDirectionBits = 12;
constexpr float kEmpty = -1.0e7f;         // empty grid slots hold a position this far away: never a conflict
constexpr float kMaxRadiusRatio = 64.0f;  // grids and paddings grow with r_max / r_min
constexpr size_t kCopyBlock = 8;          // floats copied at a time from a fine-grid row
constexpr size_t kKeepSlack = 16;         // floats keep_near may write past the points it keeps
// Coarse levels, each of cells twice as wide as the one below (tools/bench/README.md on why two).
constexpr int kLevels = 2;
// collect() reads a level for query radii of at least this many of its cells.
constexpr float kUpperFromCells = 1.0f;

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
// kSlots means it overflowed, and its samples are then read from the level below). One cache line.
struct CoarseCell {
  static constexpr uint32_t kSlots = uint32_t(sampler_detail::kCellSlots);
  float x[kSlots], y[kSlots];
};
static_assert(sizeof(CoarseCell) == 64);

// A coarse level: cells of 2^shift × 2^shift fine cells, `width` to a row of the padded grid.
struct CoarseLevel {
  ScratchArray<CoarseCell> cells;
  ScratchArray<uint8_t> counts;
};

// The scratch memory of a run, kept per thread between runs: the same thread reuses the blocks of its
// previous call instead of faulting in fresh ones (4 bytes per canvas pixel each for the radius image and
// the fine grid, 1 for the coarse grid).
struct Workspace {
  ScratchArray<float> radius, grid_x, grid_y, near_x, near_y, candidates;
  CoarseLevel levels[kLevels];  // from the lowest (finest) up
  ScratchArray<size_t> overflowed;
  ScratchArray<uint8_t> open;
  ScratchArray<uint64_t> tiles_open;
  ScratchArray<uint32_t> active;  // per tile: indices into `seeds`
  ScratchArray<uint32_t> tile_size;
  std::vector<Seed> seeds;
};
Workspace& workspace() {
  thread_local Workspace w;
  return w;
}

// All state of one sampling run; buffers are sized once, so the loops never allocate.
//
// Three grids index the samples, all aligned to the fine one. The fine grid (cell s = r_min/√2, so at most
// one sample per cell) keeps x and y in separate arrays. For large query radii it would take hundreds of
// mostly empty probes, so two coarse levels answer those instead: the lower of f×f fine cells (f the power
// of two at or above r_largest / r_min, at most 8), the upper of 2f×2f. A query reads the level whose cells
// suit its radius, and an overflowed cell sends it one level down. Every test is exact: the result is that
// of testing each candidate against all samples, in the order the header documents.
//
// The active list is kept per tile of 2^t×2^t fine cells (about 96 px): the front works through one tile
// at a time, so its grid cells and radius pixels stay in the core's cache.
class Sampler {
 public:
  Sampler(const Image<float>& detail, const Image<uint8_t>& mask, const SamplerParams& params, uint64_t seed,
          Workspace& w)
      : detail_(detail),
        mask_(mask),
        params_(params),
        width_(detail.width),
        height_(detail.height),
        rng_(seed, 0x5eed),
        w_(w) {
    const float r_largest = std::max(params.r_max, params.background_radius);
    cell_ = params.r_min / std::numbers::sqrt2_v<float>;
    inv_cell_ = 1.0f / cell_;
    level_shift_[0] = sampler_detail::lower_level_shift(params.r_min, r_largest);
    for (int level = 1; level < kLevels; ++level) level_shift_[level] = level_shift_[level - 1] + 1;
    levels_ = level_shift_[0] > 0;
    const int upper_cells = 1 << level_shift_[kLevels - 1];  // fine cells across a top-level cell
    // Candidates land up to 2 r_largest outside the canvas; the radius image and the grids are padded so
    // that they can be looked up there without bounds checks (the padding is not samplable). Queries
    // reach 3 r_largest + 0.01 from a sample. The fine grid's padding is a whole number of upper cells, so
    // that every level's cell is a block of fine cells.
    border_ = int(std::ceil(2.0f * r_largest)) + 2;
    const float reach = 3.0f * r_largest + 1.0f;
    fine_collect_limit_ = 2.5f * params.r_min + 1.0f;
    for (int level = 1; level < kLevels; ++level)
      collect_from_[level - 1] = kUpperFromCells * float(1 << level_shift_[level]) * cell_;
    screen_exact_ = 1.45f * cell_;
    occupancy_check_below_ = params.r_min * 1.001f;
    pad_ = (int(std::ceil(reach * inv_cell_)) + 2 + upper_cells - 1) / upper_cells * upper_cells;
    // +1: a position just below the canvas edge may round onto the next cell.
    const int cells_x = int(std::ceil(float(width_) * inv_cell_)) + 1;
    const int cells_y = int(std::ceil(float(height_) * inv_cell_)) + 1;
    grid_width_ = cells_x + 2 * pad_;
    const int grid_height = cells_y + 2 * pad_;
    const size_t cells = size_t(grid_width_) * size_t(grid_height);
    w_.grid_x.resize(cells + kCopyBlock);
    w_.grid_y.resize(cells + kCopyBlock);
    w_.grid_x.fill(kEmpty);
    w_.grid_y.fill(kEmpty);
    if (levels_)
      for (int level = 0; level < kLevels; ++level) {
        // Slots at and past a cell's count are never read, so only the counts need clearing.
        level_width_[level] = (grid_width_ >> level_shift_[level]) + 1;
        const size_t count = size_t(level_width_[level]) * size_t((grid_height >> level_shift_[level]) + 1);
        w_.levels[level].cells.resize(count);
        w_.levels[level].counts.resize(count);
        w_.levels[level].counts.fill(0);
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

    // Active lists: one per tile, each with room for every sample the tile can hold.
    tile_shift_ = sampler_detail::tile_shift(cell_);
    tiles_x_ = (cells_x >> tile_shift_) + 1;
    const size_t tiles = size_t(tiles_x_) * size_t((cells_y >> tile_shift_) + 1);
    // A tile holds at most one sample per fine cell, and fewer than its area (grown by the spacing) over
    // the area of a disk of half the spacing: samples lie at least r_min apart, and so do their disks.
    const double tile_side = double(cell_) * double(1 << tile_shift_), spacing = 0.999 * double(params.r_min);
    const double packing = 4.0 / std::numbers::pi * (tile_side / spacing + 1.0) * (tile_side / spacing + 1.0);
    tile_capacity_ = std::min(size_t(1) << (2 * tile_shift_), size_t(packing) + 1);
    w_.active.resize(tiles * tile_capacity_);
    w_.tile_size.resize(tiles);
    w_.tile_size.fill(0);
    w_.tiles_open.resize((tiles + 63) / 64);
    w_.tiles_open.fill(0);
    w_.seeds.clear();
    candidate_stride_ = (size_t(params.k) + kLanes - 1) / kLanes * kLanes;
    w_.candidates.resize(4 * candidate_stride_);
    w_.candidates.fill(0.0f);
    // collect() copies at most the fine cells of the box around a disk of radius `reach` grown by two
    // upper cells (and a cell's slots past its count); a throw's accepted candidates join them.
    const float span = 2.0f * reach * inv_cell_ + 4.0f * float(upper_cells) + 4.0f;
    const size_t near_capacity = std::min(cells, size_t(span * span)) + candidate_stride_ +
                                 CoarseCell::kSlots + kCopyBlock + kKeepSlack;
    w_.near_x.resize(near_capacity);
    w_.near_y.resize(near_capacity);
    const size_t box_side = size_t(2.0f * reach * inv_cell_) / size_t(1 << level_shift_[0]) + 3;
    w_.overflowed.resize(box_side * box_side);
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

  void add_to_level(int level, int row, int col, float x, float y) {
    const size_t at = size_t(row >> level_shift_[level]) * size_t(level_width_[level]) +
                      size_t(col >> level_shift_[level]);
    uint8_t& count = w_.levels[level].counts[at];
    if (count < CoarseCell::kSlots) {
      w_.levels[level].cells[at].x[count] = x;
      w_.levels[level].cells[at].y[count] = y;
    }
    count += count <= CoarseCell::kSlots;  // saturates at kSlots + 1 = overflowed
  }

  // Adds a sample known to be conflict-free. False only if rounding put it in an occupied cell.
  bool insert(float x, float y, float r) {
    // Samples lie on the canvas (x, y >= 0), where truncation is floor.
    const int col = int(x * inv_cell_), row = int(y * inv_cell_);
    const size_t cell = size_t(row + pad_) * size_t(grid_width_) + size_t(col + pad_);
    // Two samples in one cell lie less than its diagonal (r_min, up to rounding) apart, so where r is
    // larger the conflict test has ruled that out already; at r_min itself rounding might not.
    if (r < occupancy_check_below_ && w_.grid_x[cell] != kEmpty) return false;
    w_.grid_x[cell] = x;
    w_.grid_y[cell] = y;
    if (levels_)
      for (int level = 0; level < kLevels; ++level) add_to_level(level, row + pad_, col + pad_, x, y);
    const size_t tile = size_t(row >> tile_shift_) * size_t(tiles_x_) + size_t(col >> tile_shift_);
    uint32_t& size = w_.tile_size[tile];
    if (size == 0) w_.tiles_open[tile >> 6] |= uint64_t(1) << (tile & 63);
    w_.active[tile * tile_capacity_ + size++] = uint32_t(w_.seeds.size());
    ++active_size_;
    w_.seeds.push_back(Seed{{x, y}, r, 0.0f});  // detail: filled in at the end, off the critical path
    return true;
  }

  // Copies the fine-grid cells [col0, col1] of a row of the padded grid whole (empty cells hold far-away
  // points), in blocks of kCopyBlock: both the grid and near_x/near_y have that much slack past their
  // ends.
  size_t copy_fine_row(int row, int col0, int col1, size_t n) const {
    const size_t base = size_t(row) * size_t(grid_width_) + size_t(col0);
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

  // Copies the samples of cell `at` of a coarse level: its slots, or if it overflowed the cells of the
  // level below it (the fine grid below the lower level).
  size_t copy_cell(int level, size_t at, size_t n) const {
    const uint32_t count = w_.levels[level].counts[at];
    if (count <= CoarseCell::kSlots) {
      // All slots, in use or not (a fixed-size copy); only the first `count` are kept.
      std::memcpy(w_.near_x.data() + n, w_.levels[level].cells[at].x, sizeof(CoarseCell::x));
      std::memcpy(w_.near_y.data() + n, w_.levels[level].cells[at].y, sizeof(CoarseCell::y));
      return n + count;
    }
    const int row = int(at / size_t(level_width_[level])), col = int(at % size_t(level_width_[level]));
    if (level > 0) {
      for (int sub = 0; sub < 4; ++sub)
        n = copy_cell(level - 1,
                      size_t(2 * row + (sub >> 1)) * size_t(level_width_[level - 1]) + size_t(2 * col + (sub & 1)), n);
      return n;
    }
    const int side = 1 << level_shift_[0];
    for (int sub = 0; sub < side; ++sub) n = copy_fine_row(row * side + sub, col * side, col * side + side - 1, n);
    return n;
  }

  // Fills near_x/near_y with the samples closer than rho to (x, y) and returns their count. They are
  // read from the grid cells of the disk's bounding box: on the fine grid up to fine_collect_limit_, on
  // the coarsest level whose cells are no wider than rho above it; those outside the disk are dropped,
  // which spares the conflict tests about half of their work.
  size_t collect(float x, float y, float rho) {
    // Padded fine-grid coordinates of the box; every level's cell is a block of them.
    const int row0 = floor_int((y - rho) * inv_cell_) + pad_, row1 = floor_int((y + rho) * inv_cell_) + pad_;
    const int col0 = floor_int((x - rho) * inv_cell_) + pad_, col1 = floor_int((x + rho) * inv_cell_) + pad_;
    float* near_x = w_.near_x.data();
    float* near_y = w_.near_y.data();
    if (!levels_ || rho <= fine_collect_limit_) {
      size_t n = 0;
      for (int row = row0; row <= row1; ++row) n = copy_fine_row(row, col0, col1, n);
      return sampler_detail::keep_near(near_x, near_y, n, x, y, rho);
    }
    int level = 0;
    for (int up = 0; up + 1 < kLevels; ++up) level += rho >= collect_from_[up];
    const int shift = level_shift_[level];
    sampler_detail::CellBox box;
    box.cells = &w_.levels[level].cells.data()->x[0];
    box.counts = w_.levels[level].counts.data();
    box.stride = size_t(level_width_[level]);
    box.first = size_t(row0 >> shift) * box.stride + size_t(col0 >> shift);
    box.rows = (row1 >> shift) - (row0 >> shift) + 1;
    box.cols = (col1 >> shift) - (col0 >> shift) + 1;
    const sampler_detail::Collected got =
        sampler_detail::collect_cells(box, x, y, rho, near_x, near_y, w_.overflowed.data());
    size_t n = got.points;
    if (got.overflowed == 0) [[likely]]
      return n;
    // Overflowed cells: their samples come from the level below, and are narrowed to the disk likewise.
    size_t more = n;
    for (size_t i = 0; i < got.overflowed; ++i) more = copy_cell(level, w_.overflowed[i], more);
    return n + sampler_detail::keep_near(near_x + n, near_y + n, more - n, x, y, rho);
  }

  // Removes a uniformly random sample from the active list of the current tile, moving first to the
  // lowest-numbered tile with active samples when the current one has none. active_size_ must be > 0.
  Seed take_active() {
    if (w_.tile_size[tile_] == 0) {
      size_t word = 0;
      while (w_.tiles_open[word] == 0) ++word;
      tile_ = word * 64 + size_t(std::countr_zero(w_.tiles_open[word]));
    }
    uint32_t* list = w_.active.data() + tile_ * tile_capacity_;
    uint32_t& size = w_.tile_size[tile_];
    const size_t pick = rng_.below(size);
    const Seed parent = w_.seeds[list[pick]];
    list[pick] = list[--size];
    if (size == 0) w_.tiles_open[tile_ >> 6] &= ~(uint64_t(1) << (tile_ & 63));
    --active_size_;
    return parent;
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
      const Seed parent = take_active();
      const float px = parent.position.x, py = parent.position.y, r = parent.radius;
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
        uint32_t open = sampler_detail::surviving_lanes(cx + first, cy + first, cr + first, cr2 + first,
                                                        w_.near_x.data(), w_.near_y.data(), n);
        const size_t siblings = n;  // candidates accepted from here on
        const size_t lanes = std::min(kLanes, k - first);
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

  // Raster scan for samplable pixels no disk covers; a new front starts at each one whose own disk is
  // empty. Disconnected regions and thin parts the annulus jumped over get their samples here. `open`
  // holds a byte per pixel, nonzero while the pixel is samplable and uncovered.
  void fill_gaps() {
    const size_t pixels = mask_.pixels.size();
    w_.open.resize(pixels + 32);
    uint8_t* open = w_.open.data();
    if (params_.background_radius > 0.0f) {
      std::memset(open, 1, pixels);
    } else {
      const uint8_t* mask = mask_.pixels.data();
      for (size_t i = 0; i < pixels; ++i) open[i] = mask[i] != 0;
    }
    std::memset(open + pixels, 0, 32);
    size_t painted = 0;
    const auto paint_new = [&] {
      sampler_detail::clear_disks(open, width_, height_, w_.seeds.data() + painted, w_.seeds.size() - painted);
      painted = w_.seeds.size();
    };
    paint_new();
    for (size_t first = 0; first < pixels; first += 8) {
      uint64_t eight;  // the open bytes of eight pixels at once: most are covered
      std::memcpy(&eight, open + first, sizeof(eight));
      if (eight == 0) continue;
      for (size_t i = first; i < std::min(first + 8, pixels); ++i) {
        if (open[i] == 0) continue;  // covered from the start, or painted by a front started here
        open[i] = 0;
        const float x = float(i % size_t(width_)) + rng_.uniform(0.25f, 0.75f);
        const float y = float(i / size_t(width_)) + rng_.uniform(0.25f, 0.75f);
        if (try_insert(x, y)) {
          ++restarts_;
          run_front();
          paint_new();
        }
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
  float fine_collect_limit_ = 0.0f;     // collect() reads the fine grid up to this radius,
  float collect_from_[kLevels - 1] = {};  // collect() reads level l + 1 from radius collect_from_[l] on
  float screen_exact_ = 0.0f;           // screen_conflict is exact up to this radius
  float occupancy_check_below_ = 0.0f;  // insert() checks the fine cell for samples of smaller radius
  bool levels_ = false;                 // whether the coarse levels exist (r_largest > r_min)
  int level_shift_[kLevels] = {};       // a level's cells are 2^level_shift_ fine cells across
  int level_width_[kLevels] = {};       // cells per row of each level
  int tile_shift_ = 0, tiles_x_ = 0;    // a tile is 2^tile_shift_ fine cells across
  size_t tile_capacity_ = 0;            // active-list slots per tile: as many as it can hold samples
  size_t tile_ = 0;                     // the tile whose active list the front draws from
  size_t active_size_ = 0;              // active samples, all tiles together
  size_t candidate_stride_ = 0;         // candidate slots per array (k rounded up to kLanes)
  size_t candidates_ = 0, restarts_ = 0;
};

}  // namespace

void release_sampler_scratch() {
  workspace() = Workspace();
}

SampleResult sample_poisson(const Image<float>& detail, const Image<uint8_t>& mask,
                            const SamplerParams& params, uint64_t seed) {
  Stopwatch clock;
  validate(detail, mask, params);
  if (detail.empty()) return {};
  Sampler sampler(detail, mask, params, seed, workspace());
  SampleResult result = sampler.run();
  result.report.ms = clock.elapsed_ms();
  return result;
}

}  // namespace relievo
