#include "relief/style.h"

#include "core/error.h"

namespace relievo {

namespace {

// Impasto: a stroke rises to about 0.155 × its half-width. Calibrated on the bundled default model
// (models/spot.ply, `relievo generate` at default settings, 1024 px canvas): the composed height field,
// where paint piles on paint, then measures oil mean 0.0016 / max 0.0033 and clay mean 0.079 / max
// 0.16 canvas widths, against Table 3's oil 0.0014 / 0.0032 and reliefs ≈0.083–0.089 / 0.15–0.20. One
// factor serves both: the paper's own relief/oil ratio is 47× at the maximum and 63× at the mean.
constexpr float kOilRatio = 0.155f;

}  // namespace

std::string_view style_name(Style style) {
  switch (style) {
    case Style::oil:
      return "oil";
    case Style::clay:
      return "clay";
    case Style::bronze:
      return "bronze";
    case Style::stone:
      return "stone";
  }
  return "oil";
}

Style parse_style(std::string_view name) {
  for (Style s : kAllStyles)
    if (style_name(s) == name) return s;
  throw UsageError("unknown style '" + std::string(name) + "' (expected oil, clay, bronze or stone)");
}

float height_ratio(Style style) {
  return is_relief(style) ? kOilRatio * kReliefToOilHeight : kOilRatio;
}

}  // namespace relievo
