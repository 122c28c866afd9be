// triangulate_polygon: splits one polygonal face of a mesh file into triangles that cover it once.
#pragma once

#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
#include <span>
#include <vector>

namespace relievo {

/// What a polygon turned out to be, and so how it was split.
enum class PolygonShape {
  convex,      ///< every corner turns the same way, once around: the fan from the first corner
  concave,     ///< simple but with reflex corners: ear clipping
  not_simple,  ///< self-intersecting, zero-area or otherwise without ears: the fan from the first corner
  too_large,  ///< not convex and more than kMaxSplitCorners corners: nothing appended (the caller refuses it)
};

/// The most corners a non-convex polygon may have to be split (the crossing test and ear clipping cost
/// grows with the square of the corner count). Convex polygons of any size are fanned in O(n).
inline constexpr size_t kMaxSplitCorners = 4096;

/// Appends the triangles of the polygon `polygon` (vertex indices into `positions`, in order, n >= 3) to
/// `triangles`, each wound as the polygon is: n − 2 of them, less one for each corner that repeats the
/// corner before it (such a corner only adds a zero-length edge and is left out).
///
/// The polygon is read in the plane of its Newell normal (its area vector): the corners are projected
/// along the normal's largest axis, which keeps a planar polygon's shape up to an affine map, so
/// convexity, simplicity and the ears are those of the polygon itself. A convex polygon gets the fan
/// from its first corner, the split every mesh tool uses. A concave one is split by ear clipping: a
/// corner is an ear when it turns the polygon's way and no other non-convex corner lies in or on its
/// triangle; ears are cut off in polygon order until three corners remain. The triangles then cover
/// the polygon exactly once, with no triangle outside it. A polygon whose edges cross, or with zero
/// area, or without an ear at some step, gets the fan too, and the caller is told so.
/// Ear clipping gives up (the polygon is fanned as not_simple) after a fixed budget of ear tests, so no
/// polygon, however crafted, costs more than that budget.
/// Cost: O(n) for convex polygons, O(n²) typical for the others, bounded by the budget.
/// @pre every index is < positions.size()
PolygonShape triangulate_polygon(const std::vector<glm::vec3>& positions, std::span<const uint32_t> polygon,
                                 std::vector<glm::uvec3>& triangles);

}  // namespace relievo
