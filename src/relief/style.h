// Style: the look of the volumetric strokes. Oil is impasto (thin paint on a canvas) laid with a brush;
// knife is impasto laid with a painting knife; clay, bronze and stone are reliefs, about fifty times
// higher (volumetric-strokes.txt §2.3.3) and differing from each other in material only (the
// compose/render stages pick the material by style).
//
// The style table: besides the height ratio, a painting style sets how its strokes' colours vary
// (stroke_colors) and what marks its tool leaves in the paint (brush_marks); reliefs keep smooth strokes
// in their one material.
#pragma once

#include <array>
#include <string>
#include <string_view>

#include "relief/bristles.h"
#include "strokes/stroke_colors.h"

namespace relievo {

enum class Style { oil, clay, bronze, stone, knife };

/// Every style, in declaration order.
inline constexpr std::array<Style, 5> kAllStyles{Style::oil, Style::clay, Style::bronze, Style::stone,
                                                 Style::knife};

/// "oil", "clay", "bronze", "stone", "knife".
std::string_view style_name(Style style);

/// The style named `name` (exactly as style_name spells it).
/// @throws UsageError naming the value and the accepted names.
Style parse_style(std::string_view name);

/// True for the relief styles (clay, bronze, stone).
inline bool is_relief(Style style) {
  return style == Style::clay || style == Style::bronze || style == Style::stone;
}

/// How many times higher a relief stroke stands than the same impasto stroke (§2.3.3: "approximately
/// fifty times").
inline constexpr float kReliefToOilHeight = 50.0f;

/// The default height ratio of a style: a spine vertex is raised to ratio × (its mean distance to the
/// boundary vertices joined to it), so a disc of radius R peaks at about ratio × R before smoothing.
/// Calibrated on realistic stroke groups to land near Table 3 of the core paper (see style.cpp).
float height_ratio(Style style);

/// The colour variation of a style's strokes. Oil and knife: each stroke's one colour jittered by
/// ± 0.03 OKLab lightness, ± 12 % chroma and ± 6° hue (knife: ± 0.025, 10 %, 4°), drifting along a group
/// (60 % of the jitter carried from stroke to stroke). Reliefs: none (their colour is the material).
StrokeColorParams stroke_colors(Style style);

/// The marks a style's tool leaves. Oil: bristle ridges 0.0055 canvas widths apart (± 20 %), grooves 40 %
/// of the paint deep, loads in [0.5, 1], 25 % more paint at the start, bristles running dry over the last
/// quarter, ± 8 % brightness streaks. Knife: a flat top at 55 % of the crest with ridges along both edges
/// (+ 60 %), faint drag lines. Reliefs: none.
BrushMarks brush_marks(Style style);

}  // namespace relievo
