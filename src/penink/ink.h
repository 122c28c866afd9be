// Ink marks from stroke paths with a thickness per vertex (Winkenbach & Salesin 1996, §2.1, §3.1, §4.2):
// hatching strokes with a seeded variation of thickness and waviness so that they do not look
// mechanical, dashed where they are thinner than the pen's minimum, broken into short pieces (wood
// grain), or stipples scattered along the path.
#pragma once

#include <glm/glm.hpp>

#include <vector>

#include "core/rng.h"
#include "vector/drawing.h"

namespace relievo {

/// A stroke path vertex in the image with the ink thickness wanted there (pixels; 0 = none).
struct InkSample {
  glm::vec2 pixel{0.0f};
  float thickness = 0.0f;
};

struct InkStyle {
  float thickness_min = 0.4f;      ///< thinnest line the pen draws, pixels; thinner ones become dashes
  float dash_period = 6.0f;        ///< dash + gap length of a dashed stroke, pixels
  float thickness_jitter = 0.15f;  ///< relative amplitude of the slow thickness variation, [0, 1]
  float waviness = 0.35f;          ///< amplitude of the centreline's sideways wave, pixels
  float wave_length = 48.0f;       ///< its wavelength, pixels
};

/// The strokes of one path: the centreline waved sideways, thicknesses varied, pieces where the
/// thickness is at least style.thickness_min drawn solid, thinner non-zero ones dashed at that width with
/// a duty cycle θ / thickness_min (the same ink per length), nothing where it is 0.
std::vector<StrokePath> ink_strokes(const std::vector<InkSample>& samples, const InkStyle& style, Rng& rng);

/// Cuts strokes into pieces of random length in [piece_min, piece_max] pixels separated by gaps in
/// [gap_min, gap_max] (wood grain).
std::vector<StrokePath> broken_strokes(const std::vector<StrokePath>& strokes, float piece_min, float piece_max,
                                       float gap_min, float gap_max, Rng& rng);

struct StippleStyle {
  float diameter = 1.6f;        ///< mean stipple diameter, pixels
  float spacing_jitter = 0.5f;  ///< spacing varies by a factor in [1 − j, 1 + j]
  float offset = 1.0f;          ///< largest sideways offset from the path, pixels
};

/// Stipples along a path: dots whose mean spacing π·D²/(4·θ) puts down the ink a stroke of thickness θ
/// would, the spacing randomised, each dot offset sideways at random. Each dot is a 10-gon.
std::vector<InkPolygon> stipples(const std::vector<InkSample>& samples, const StippleStyle& style, Rng& rng);

}  // namespace relievo
