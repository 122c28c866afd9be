// Tone mapping (§7) and cross hatches (§8). Every rib is a stroke of constant width w whose black core
// is (1 − c)·w wide, c the shade resampled at the rib's vertices and clamped to [c_min, c_max], flanked
// by two white bands; the ribs of a fishbone are drawn in bit-reversed index order, so where they crowd
// the later ones paint out parts of the earlier ones and the survivors stay evenly spread. Where the
// shade falls below c_min, cross hatches run along the fishbone's columns (the minimum curvature
// direction), black core only, the offset grey value c′ = c − c_min giving their width −(c′/c_min)·w
// (at most (1 − c_min)·w), so hatches and cross hatches together darken to about c.
#pragma once

#include <cstdint>
#include <vector>

#include "core/image.h"
#include "lineart/fishbone.h"
#include "vector/drawing.h"

namespace relievo {

struct ToneParams {
  float width = 5.0f;         ///< stroke width w, pixels (the rib distance gives the full tone range)
  float c_min = 0.2f;         ///< darkest grey the hatches reach; cross hatches below it
  float c_max = 0.9f;         ///< lightest grey: the black core is never thinner than (1 − c_max)·w
  bool cross_hatches = true;  ///< add cross hatches where c < c_min
  int cross_every = 2;        ///< cross hatches along every this many rib columns (column distance =
                              ///< cross_every × rib edge length)
  float min_width = 0.05f;    ///< black pieces thinner than this (pixels) are left out
};

/// rev(j): the lowest `bits` bits of j in reverse order.
uint32_t bit_reverse(uint32_t j, int bits);

/// 0 … n−1 in bit-reversed order: rev(0), rev(1), … over the smallest power of two ≥ n, skipping
/// values ≥ n (the paper's drawing order: the even lines first, then 4i + 1, then 8i + 3, …).
std::vector<size_t> bit_reversed_order(size_t n);

/// The strokes of one fishbone, in drawing order.
struct HatchStrokes {
  std::vector<StrokePath> bands;  ///< white bands: the full width w, one per drawn rib
  std::vector<StrokePath> cores;  ///< black cores, cores[i] painted right after bands[i]
  std::vector<StrokePath> cross;  ///< cross-hatch pieces (black only)
};

/// Tone-maps a fishbone against `shade` (grey in [0, 1], sampled bilinearly at every rib vertex).
/// @param order  drawing order of the ribs (e.g. bit_reversed_order(ribs.size())); the filler ribs follow
///               them, in their own bit-reversed order
HatchStrokes tone_map(const Fishbone& fishbone, const Image<float>& shade, const ToneParams& params,
                      const std::vector<size_t>& order);

/// The hatch polygons in painting order: per rib its white band, then its black core.
DrawingGroup hatch_group(const HatchStrokes& strokes, const std::string& id);

/// Black polygons of a set of strokes.
DrawingGroup black_group(const std::vector<StrokePath>& strokes, const std::string& id);

}  // namespace relievo
