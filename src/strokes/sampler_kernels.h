// Internal to the Poisson sampler: its data-parallel inner loops. The conflict test and the candidate
// throw are compiled for AVX-512, AVX2 and the baseline instruction set, chosen at run time; the others
// use SSE2 where present. All of them give the same bits on every instruction set (no fused
// multiply-add: the file is built with -ffp-contract=off).
#pragma once

#include <cstddef>
#include <cstdint>
#include <numbers>

#include "strokes/stroke.h"

namespace relievo::sampler_detail {

/// Candidates tested together against one parent's neighbourhood.
constexpr size_t kLanes = 32;

/// Bit t (t < kLanes) set when candidate t (cx, cy, radius cr, squared radius cr2) lies on a samplable
/// pixel (cr[t] > 0) and no point (qx[j], qy[j]), j < n, lies closer than its radius (d² < cr2[t]).
uint32_t surviving_lanes(const float* cx, const float* cy, const float* cr, const float* cr2, const float* qx,
                         const float* qy, size_t n);
/// surviving_lanes in plain loops: the same result where AVX-512 is missing.
uint32_t surviving_lanes_portable(const float* cx, const float* cy, const float* cr, const float* cr2,
                                  const float* qx, const float* qy, size_t n);

/// The parameters of one parent's candidate throw.
struct Throw {
  float x = 0.0f, y = 0.0f;  ///< the parent, pixels
  float radius = 0.0f;       ///< its radius r': candidates land in the annulus [r', 2r']
  uint32_t key = 0;          ///< random key of this throw; candidate t uses hash(key, t)
};

/// The radius image a throw reads: r(x) per pixel, padded by `border` pixels on each side, `stride`
/// values per row, <= 0 where sampling is not allowed. Pixel (⌊x⌋, ⌊y⌋) holds r at position (x, y).
struct RadiusImage {
  const float* values = nullptr;
  ptrdiff_t stride = 0;
  ptrdiff_t border = 0;
};

/// Throws `count` candidates (a multiple of kLanes): candidate t at angle 2π·(h >> 20)/4096 (with the
/// half-step offset of the direction table) and distance r'·(1 + (h & 0xfffff)/2^20) from the parent,
/// h = candidate_bits(key, t). Writes its position, r(position) and r(position)² into cx, cy, cr, cr2 and
/// returns the largest r. `dir_x`/`dir_y` are the 4096-entry direction table.
float throw_candidates(const Throw& parent, const RadiusImage& radius, const float* dir_x, const float* dir_y,
                       size_t count, float* cx, float* cy, float* cr, float* cr2);

/// throw_candidates in plain loops, vectorised by the compiler (for AVX2 or the baseline): the same
/// results, bit for bit, as the AVX-512 kernel throw_candidates uses where the processor has it.
float throw_candidates_portable(const Throw& parent, const RadiusImage& radius, const float* dir_x,
                                const float* dir_y, size_t count, float* cx, float* cy, float* cr, float* cr2);

/// Keeps, in order and in place, the points (qx[j], qy[j]) of j < n that lie closer than rho to (x, y)
/// (d² < rho², in float) and returns their count. Both arrays need 16 floats of room past n.
size_t keep_near(float* qx, float* qy, size_t n, float x, float y, float rho);
/// keep_near in a plain loop: the same result where AVX-512 is missing.
size_t keep_near_portable(float* qx, float* qy, size_t n, float x, float y, float rho);

/// Floats a coarse grid cell holds: kCellSlots x coordinates, then kCellSlots y coordinates.
constexpr size_t kCellSlots = 8;

/// A box of coarse grid cells: `rows` × `cols` cells from cell `first`, rows `stride` cells apart. Cell i
/// is the 2·kCellSlots floats at cells + 2·kCellSlots·i, of which the first counts[i] points are in use; a
/// count above kCellSlots marks a cell that overflowed (its points are elsewhere).
struct CellBox {
  const float* cells = nullptr;
  const uint8_t* counts = nullptr;
  size_t first = 0, stride = 0;
  int rows = 0, cols = 0;
};

/// The result of collect_cells: points appended, and overflowed cells listed.
struct Collected {
  size_t points = 0, overflowed = 0;
};

/// Appends to near_x/near_y, in cell order, the points in use of the box's cells that lie closer than rho
/// to (x, y) (d² < rho², in float), and writes the index of each overflowed cell to `overflowed` (room for
/// one per cell of the box). Both point arrays need kCellSlots floats of room past the last point.
Collected collect_cells(const CellBox& box, float x, float y, float rho, float* near_x, float* near_y,
                        size_t* overflowed);
/// collect_cells in plain loops: the same result where AVX-512 is missing.
Collected collect_cells_portable(const CellBox& box, float x, float y, float rho, float* near_x, float* near_y,
                                 size_t* overflowed);

/// Sets to 0 the bytes of the pixels whose centres lie inside the seeds' disks (position, radius), in a
/// row-major map of one byte per pixel of a width×height image with 32 bytes of room past its end. The
/// pixels of a disk's row are those of sampler_detail::disk_spans.
void clear_disks(uint8_t* open, int width, int height, const Seed* seeds, size_t count);
/// clear_disks in plain loops: the same result where AVX-512 is missing.
void clear_disks_portable(uint8_t* open, int width, int height, const Seed* seeds, size_t count);

/// The random bits of candidate t of a throw: a 32-bit finaliser of a Weyl sequence on the throw's key.
inline uint32_t candidate_bits(uint32_t key, uint32_t t) {
  uint32_t h = key + (t + 1u) * 0x9e3779b9u;
  h ^= h >> 16;
  h *= 0x85ebca6bu;
  h ^= h >> 13;
  h *= 0xc2b2ae35u;
  h ^= h >> 16;
  return h;
}

/// row[x] = r_max + slope · clamp_detail(detail[x]) where mask[x] != 0, else `outside`, for x < n.
void fill_radius_row(float* row, const float* detail, const uint8_t* mask, size_t n, float r_max, float slope,
                     float outside);


/// log2 of the lower coarse level's cell in fine cells: the power of two at or above r_largest / r_min,
/// at most 8 (the upper level's cell is twice as wide). 0 means the fine grid alone.
inline int lower_level_shift(float r_min, float r_largest) {
  const float ratio = r_largest / r_min;
  int shift = 0;
  while (shift < 3 && float(1 << shift) < ratio) ++shift;
  return shift;
}

/// log2 of a tile's side in fine cells of side `cell` px: the power of two nearest to 96 px, from 2 to
/// 2^10 cells. The front draws its parents from one tile's active list at a time.
inline int tile_shift(float cell) {
  int shift = 1;
  while (shift < 10 && float(1 << shift) * cell * std::numbers::sqrt2_v<float> < 96.0f) ++shift;
  return shift;
}

/// ⌈v⌉ and ⌊v⌋ for |v| < 2^31, without the library call baseline x86-64 needs for rounding.
inline int ceil_int(float v) {
  const int t = int(v);
  return t + int(float(t) < v);
}
inline int floor_int(float v) {
  const int t = int(v);
  return t - int(float(t) > v);
}

}  // namespace relievo::sampler_detail
