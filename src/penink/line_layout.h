// Where the hatching lines of one direction go in each chart's parameter domain (Winkenbach & Salesin
// 1996, §3.1): the maximum stretching factor ρ̄ of every line, the stepping technique that spreads
// neighbouring lines σ·d̄′ apart in the image, the filler lines that recursively halve the gaps, and the
// thickness of each line's stroke.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

#include "canvas/canvas.h"
#include "mesh/mesh.h"
#include "penink/domain.h"
#include "penink/stretching.h"

namespace relievo {

/// ρ̄(s) of the lines n·(u, v) = s of one chart: the largest stretching factor of any visible pixel of
/// the chart within a bin of s (and its two neighbours), over the chart's visible range of s.
struct StretchTable {
  float s_min = 0.0f;              ///< first bin's start
  float bin = 1.0f;                ///< bin width (uv units)
  std::vector<float> rho_bar;      ///< per bin; 0 where no visible pixel falls
  double rho_mean = 0.0;           ///< mean ρ over the chart's visible pixels
  size_t pixels = 0;               ///< visible pixels of the chart

  float s_max() const { return s_min + bin * float(rho_bar.size()); }
  /// ρ̄ of the bin holding s (0 outside).
  float at(float s) const;
};

/// The tables of every chart c for lines with unit normal normals[c] (uv space), from the canvas's surface
/// layers (face, barycentric). Bins are about a quarter pixel wide at the chart's largest ρ, at most 2^16.
/// @pre canvas has surface layers.
std::vector<StretchTable> stretch_tables(const Canvas& canvas, const Mesh& mesh, const SurfaceDomain& domain,
                                         const std::vector<FaceFrame>& frames,
                                         const PixelProjection& projection,
                                         const std::vector<glm::vec2>& normals);

/// One hatching line n·(u, v) = offset of a chart.
struct HatchLine {
  uint32_t chart = 0;
  float offset = 0.0f;   ///< s of the line (uv units)
  int level = 0;         ///< 0: a line of the σ·d̄′ spread; ℓ > 0: a filler of recursion level ℓ
  float rho_bar = 0.0f;  ///< ρ̄ of the line (pixels per uv unit)
};

struct LayoutParams {
  float spacing = 4.0f;       ///< d̄′ = θ̄ / T̄, pixels
  float spreading = 4.0f;     ///< σ in [1, 8]: level-0 lines are σ·d̄′ apart
  float step_fraction = 0.01f;  ///< δ = step_fraction · d̄′ / ρ̄ (the paper's 0.01)
  bool constant = false;      ///< the naïve layout: lines evenly spaced in the parameter, d̄′ apart where
                              ///< ρ is the chart's mean, and no fillers (Fig. 2, left)
};

/// The deepest filler level that can draw ink: the largest ℓ with 2^(ℓ−1) < σ (0 for σ ≤ 1).
int max_filler_level(float spreading);

/// The lines of one chart, sorted by offset. Level-0 lines come from the stepping technique: from each
/// line, steps δ = step_fraction·d̄′/ρ̄_i accumulate Σ ρ̄(s_j)·δ until it reaches σ·d̄′. Between two
/// neighbouring lines of levels < ℓ a filler of level ℓ lies where the accumulated image distance is
/// halved, down to max_filler_level(σ).
std::vector<HatchLine> layout_lines(const StretchTable& table, uint32_t chart, const LayoutParams& params);

/// Stroke thickness θ (pixels) of a line of `level` where the target tone is `tone`, the darkest tone
/// T̄ = tone_max and ρ/ρ̄ = rho_ratio: level 0 min{θ̄, σ·T/T̄·ρ/ρ̄·θ̄} (σ = 1: the paper's
/// θ = T/T̄·ρ/ρ̄·θ̄); a filler of level ℓ adds the tone its lower-level neighbours (full θ̄, d′_(ℓ−1)
/// apart) leave: θ = min{θ̄, (σ·T·ρ/(2^(ℓ−1)·T̄·ρ̄) − 1)·θ̄}, 0 where that is negative. (Each filler's
/// own spacing is d′_(ℓ−1), so this balances T = T_(ℓ−1) + T_ℓ exactly; the printed expression, with
/// d′_ℓ in both terms, leaves a uniform tone at 3/4 of T̄ for σ = 4.)
float hatch_thickness(int level, float tone, float tone_max, float rho_ratio, float spreading,
                      float thickness_max);

}  // namespace relievo
