// Pen-plotter output of a painted line drawing. Painted strokes may carry white bands that paint out
// parts of the strokes drawn before them (the line-art tone mapping); a pen cannot paint white, so the
// over-painting is resolved geometrically first: at every centreline sample of a black core the
// cross-section interval of the core loses the intervals that later white bands cover, and the widest
// interval left is the visible piece there. Visible widths become parallel pen passes of one pen
// width, and the passes are ordered greedily (nearest free end next, a pass may run backwards) to cut
// the pen-up travel.
#pragma once

#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "vector/drawing.h"

namespace relievo {

/// One stroke as painted: its black core and, when band_width > 0, a white band of that constant width
/// along the same centreline painted just before the core.
struct PaintedStroke {
  StrokePath core;
  float band_width = 0.0f;
};

/// The black that stays visible when `strokes` are painted in order: pieces of the cores (centreline
/// moved to the middle of the visible interval, width that interval's), split where nothing is left.
std::vector<StrokePath> visible_black(const std::vector<PaintedStroke>& strokes);

/// Parallel pen passes filling each stroke's width with a pen `pen_width` wide: a stroke w wide takes
/// ⌈w / pen⌉ passes (at least one), spread evenly across it; a pass ends where the stroke gets too
/// narrow to need it.
std::vector<std::vector<glm::vec2>> pen_passes(const std::vector<StrokePath>& strokes, float pen_width);

struct PenPlan {
  std::vector<std::vector<glm::vec2>> paths;  ///< in plotting order, each in its drawing direction
  double pen_up_before = 0.0;                 ///< pen-up travel in the given order, from the origin (pixels)
  double pen_up_after = 0.0;                  ///< the same in the planned order
  double pen_down = 0.0;                      ///< total length drawn
};

/// Orders paths nearest-end-first from the origin (reversing a path when its far end is nearer).
PenPlan plan_pen_order(std::vector<std::vector<glm::vec2>> paths);

/// The plan as SVG 1.1 polylines of the pen's width (stroke, no fill), width_mm wide.
std::string plotter_svg(const PenPlan& plan, int width, int height, float width_mm, float pen_width);

}  // namespace relievo
