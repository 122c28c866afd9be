// Drawing: resolution-independent line art as filled ink polygons, shared by the line families. A stroke
// is a centreline with a width per vertex (StrokePath); its ink is the outline polygon around it
// (stroke_outline), so the SVG writer and the polygon rasterizer draw exactly the same shapes. Pixel
// units, origin top-left, y down.
#pragma once

#include <glm/glm.hpp>
#include <string>
#include <vector>

namespace relievo {

/// The colour a polygon is filled with.
enum class Ink { black, white };

/// A centreline with a full width at every vertex (pixels).
struct StrokePath {
  std::vector<glm::vec2> points;
  std::vector<float> widths;  ///< one per point, >= 0
};

/// A closed polygon filled with one ink (nonzero winding rule).
struct InkPolygon {
  std::vector<glm::vec2> points;  ///< at least 3, implicitly closed
  Ink ink = Ink::black;
};

/// Polygons painted in order, under one name (an SVG <g>).
struct DrawingGroup {
  std::string id;  ///< unique in the drawing; letters, digits, '-' and '_'
  std::vector<InkPolygon> polygons;
  float opacity = 1.0f;  ///< fill opacity of the group in SVG (fill-opacity below 1), (0, 1]
};

/// The whole picture: white paper of width × height pixels and its groups, painted in order.
struct Drawing {
  int width = 0;
  int height = 0;
  std::vector<DrawingGroup> groups;
};

/// The outline of a stroke with butt ends: each vertex offset by ± width/2 along the averaged normal of
/// its two edges (the miter clamped to twice the half width), left side forward, right side back.
/// Consecutive duplicate points are skipped; empty for fewer than two distinct points.
std::vector<glm::vec2> stroke_outline(const StrokePath& stroke);

/// Total length of the centrelines of a set of strokes (pixels).
double ink_length(const std::vector<StrokePath>& strokes);

/// Splits a stroke where its width falls below `min_width` into the pieces that stay at or above it.
std::vector<StrokePath> split_by_width(const StrokePath& stroke, float min_width);

}  // namespace relievo
