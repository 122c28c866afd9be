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
    case Style::knife:
      return "knife";
  }
  return "oil";
}

Style parse_style(std::string_view name) {
  for (Style s : kAllStyles)
    if (style_name(s) == name) return s;
  throw UsageError("unknown style '" + std::string(name) + "' (expected oil, clay, bronze, stone or knife)");
}

float height_ratio(Style style) {
  return is_relief(style) ? kOilRatio * kReliefToOilHeight : kOilRatio;
}

}  // namespace relievo

namespace relievo {

StrokeColorParams stroke_colors(Style style) {
  StrokeColorParams p;
  if (is_relief(style)) {
    p.lightness_jitter = p.chroma_jitter = p.hue_jitter = 0.0f;
  } else if (style == Style::knife) {
    p.lightness_jitter = 0.025f;
    p.chroma_jitter = 0.10f;
    p.hue_jitter = 4.0f;
  }
  return p;
}

BrushMarks brush_marks(Style style) {
  BrushMarks m;
  if (style == Style::oil) {
    m.enabled = true;
    m.bristle_spacing = 0.0055f;
    m.ridge_depth = 0.4f;
  } else if (style == Style::knife) {
    // A knife drags a few shallow lines through a flat slab of paint and leaves ridges along its edges.
    m.enabled = true;
    m.bristle_spacing = 0.009f;
    m.ridge_depth = 0.12f;
    m.start_load = 0.2f;
    m.tail = 0.15f;
    m.streaks = 0.03f;
    m.plateau = 0.55f;
    m.edge_ridge = 0.6f;
  }
  return m;
}

}  // namespace relievo
