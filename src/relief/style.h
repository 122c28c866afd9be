// Style: the look of the volumetric strokes. Oil is impasto (thin paint on a canvas); clay, bronze and
// stone are reliefs, about fifty times higher (volumetric-strokes.txt §2.3.3) and differing from each
// other in material only (the compose/render stages pick the material by style).
#pragma once

#include <array>
#include <string>
#include <string_view>

namespace relievo {

enum class Style { oil, clay, bronze, stone };

/// Every style, in declaration order.
inline constexpr std::array<Style, 4> kAllStyles{Style::oil, Style::clay, Style::bronze, Style::stone};

/// "oil", "clay", "bronze", "stone".
std::string_view style_name(Style style);

/// The style named `name` (exactly as style_name spells it).
/// @throws UsageError naming the value and the accepted names.
Style parse_style(std::string_view name);

/// True for the relief styles (clay, bronze, stone).
inline bool is_relief(Style style) {
  return style != Style::oil;
}

/// How many times higher a relief stroke stands than the same impasto stroke (§2.3.3: "approximately
/// fifty times").
inline constexpr float kReliefToOilHeight = 50.0f;

/// The default height ratio of a style: a spine vertex is raised to ratio × (its mean distance to the
/// boundary vertices joined to it), so a disc of radius R peaks at about ratio × R before smoothing.
/// Calibrated on realistic stroke groups to land near Table 3 of the core paper (see style.cpp).
float height_ratio(Style style);

}  // namespace relievo
