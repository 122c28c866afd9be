// Internal to the Poisson sampler: its kernels written out for AVX-512 (the compiler does not use the
// hardware gathers on its own), for the dispatchers in sampler_kernels.cpp. Each gives the same bits as
// its portable loop: the same IEEE operations in the same order, no fused multiply-add.
#pragma once

#include <cstddef>
#include <cstdint>

#include "strokes/sampler_kernels.h"

namespace relievo::sampler_detail {

/// Whether this processor runs the kernels below (AVX-512 F, VL and BW, detected once).
bool has_avx512();

/// throw_candidates with hardware gathers for the direction table and the radius image.
float throw_candidates_avx512(const Throw& parent, const RadiusImage& radius, const float* dir_x,
                              const float* dir_y, size_t count, float* cx, float* cy, float* cr, float* cr2);

/// keep_near with compress instructions, 16 points at a time.
size_t keep_near_avx512(float* qx, float* qy, size_t n, float x, float y, float rho);

/// collect_cells with masked compares and compress instructions, a cell at a time.
Collected collect_cells_avx512(const CellBox& box, float x, float y, float rho, float* near_x, float* near_y,
                               size_t* overflowed);

/// surviving_lanes with the candidates in two registers and the hits kept in mask registers.
uint32_t surviving_lanes_avx512(const float* cx, const float* cy, const float* cr, const float* cr2,
                                const float* qx, const float* qy, size_t n);

/// clear_disks with one masked store per row of up to 32 pixels.
void clear_disks_avx512(uint8_t* open, int width, int height, const Seed* seeds, size_t count);

}  // namespace relievo::sampler_detail
