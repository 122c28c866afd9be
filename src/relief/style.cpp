#include "relief/style.h"

#include "core/error.h"

namespace relievo {

namespace {

// Impasto: paint about a third as high as a stroke is half wide. With the stroke sizes of the default
// stroke stage (groups a few pixels to ~10 px half-wide on a 1024 px canvas) and the default smoothing,
// single strokes peak at ~0.001–0.003 canvas widths, the range of Table 3's oil painting before paint
// piles on paint.
constexpr float kOilRatio = 0.36f;

}  // namespace

std::string_view style_name(Style style) {
  switch (style) {
    case Style::oil: return "oil";
    case Style::clay: return "clay";
    case Style::bronze: return "bronze";
    case Style::stone: return "stone";
  }
  return "oil";
}

Style parse_style(std::string_view name) {
  for (Style s : kAllStyles)
    if (style_name(s) == name) return s;
  throw UsageError("unknown style '" + std::string(name) + "' (expected oil, clay, bronze or stone)");
}

float height_ratio(Style style) { return is_relief(style) ? kOilRatio * kReliefToOilHeight : kOilRatio; }

}  // namespace relievo
