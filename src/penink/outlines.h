// outlines: the outline strokes of a pen-and-ink drawing (Winkenbach & Salesin 1996, §3.3.1), drawn along
// the edges of the planar map of the visible surfaces. The planar map is read off the canvas G-buffer:
// its regions are the pixels of one object, one orientation (front or back face toward the eye) and one
// continuous depth; its edges run along pixel boundaries. Each edge gets one type:
//   o1 between_objects  two regions of different objects;
//   o2 orientation      one object, faces of opposite orientation, and the boundary to the background
//                       (the silhouette fold, beyond which the object turns its back faces to the eye);
//   o3 depth            one object and orientation, a depth discontinuity (a fold of the object in front
//                       of another part of itself);
//   o4 crease           a C¹ discontinuity: a mesh edge whose dihedral angle exceeds crease_degrees,
//                       projected and kept where a depth test against the canvas finds it visible; and
//                       pixel boundaries across which the canvas normals turn by more than that angle,
//                       away from those edges (where parts of one mesh meet or cross without sharing
//                       an edge: the teapot's spout and handle on its body).
// Edges are linked into paths per type (as many adjacent edges as possible, broken at junctions), the
// pixel stair-steps replaced by the edge midpoints and smoothed, the paths simplified, and every point
// given a width from the tone of the surface (outlines fade in highlights) and the contrast of the two
// adjoining regions (a weak tone difference needs a darker line), with user weights.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "canvas/camera.h"
#include "canvas/canvas.h"
#include "core/image.h"
#include "mesh/mesh.h"
#include "vector/drawing.h"

namespace relievo {

/// The paper's outline cases o1–o4.
enum class EdgeType : uint8_t {
  between_objects = 1,  ///< o1
  orientation = 2,      ///< o2 (silhouettes, with the boundary to the background)
  depth = 3,            ///< o3
  crease = 4,           ///< o4
};
inline constexpr int kEdgeTypes = 4;

/// Settings of one outline type.
struct InkOutlineTypeParams {
  bool enabled = true;
  float width = 0.003f;  ///< full stroke width, fraction of the canvas width (0.003 = 3.1 px at 1024)
};

struct InkOutlineParams {
  /// Per type, indexed by int(EdgeType) - 1: o1, o2, o3, o4.
  InkOutlineTypeParams types[kEdgeTypes] = {{true, 0.003f}, {true, 0.003f}, {true, 0.0025f}, {true, 0.002f}};
  /// How far the surface tone thins an outline, in [0, 1]: width × (1 - tone_weight·(1 - min(1, t /
  /// tone_full))), t the darkness of the surface beside the edge (the nearer side). 1: an outline beside
  /// a white highlight vanishes.
  float tone_weight = 0.7f;
  float tone_full = 0.35f;  ///< darkness (in (0, 1]) from which an outline keeps its full width
  /// How far a strong contrast between the two adjoining regions thins an outline, in [0, 1]: width ×
  /// (1 - contrast_weight·min(1, c / contrast_full)), c = |t_a - t_b| (the background counts as white).
  float contrast_weight = 0.4f;
  float contrast_full = 0.5f;  ///< tone difference (in (0, 1]) at which the contrast thinning is complete
  /// Dihedral angle (between the face normals, degrees) above which an edge is a crease.
  float crease_degrees = 40.0f;
  /// Relative view depth by which a crease may miss the canvas surface and still count as visible.
  float crease_depth_tolerance = 0.01f;
  /// Crease pieces shorter than this (fraction of the canvas width) are dropped: the specks a scanned
  /// mesh's noise leaves, not the lines of its form.
  float crease_min_length = 0.01f;
  bool two_sided_canvas = false;  ///< the canvas was rendered with cull_back_faces = false: the back faces it
                                  ///< shows are regions of their own (o2 against the front faces); off, every
                                  ///< visible pixel faces the eye and no pass over the back faces runs
  float depth_jump = 0.01f;  ///< relative view-depth jump between 4-neighbours of one object that is an edge,
                             ///< on top of what the surface's slope explains
  float slope_allowance = 2.5f;  ///< how many times the smaller one-sided depth step beside a pair its jump
                                 ///< may reach before it counts (steep, continuous surfaces are no edge)
  float smoothing = 1.5f;        ///< Gaussian σ along the path, pixels, over the pixel-boundary midpoints
  float simplify = 0.15f;        ///< Douglas–Peucker tolerance, pixels (position and width)
  float min_length = 4.0f;       ///< paths shorter than this (pixels) are dropped
  float min_width = 0.3f;        ///< paths are split where their width falls below this (pixels)
};

/// One outline stroke: its type and its centreline with a width per point (pixels, canvas space).
struct OutlinePath {
  EdgeType type = EdgeType::orientation;
  StrokePath path;
};

/// The outline strokes of the canvas. Deterministic: the same input gives the same paths whatever the
/// thread count (the independent passes run in parallel). Paths come per type (o1, o2, o3, o4), in a
/// fixed scan order.
/// @param canvas  the G-buffer (object_id, depth, normal, shade are read)
/// @param camera  the camera it was rendered with (CanvasResult::camera)
/// @param mesh    the mesh it was rendered from (creases, and the back faces with two_sided_canvas)
/// @param tone    optional canvas-sized darkness in [0, 1] (0 white) for the width rules; default 1 - shade
/// @throws InputError when the canvas and camera sizes differ, the tone image is mis-sized, or a parameter
///         is out of range (weights outside [0, 1], non-positive tone_full/contrast_full, negative widths,
///         crease_degrees outside [0, 180])
std::vector<OutlinePath> extract_outlines(const Canvas& canvas, const Camera& camera, const Mesh& mesh,
                                          const InkOutlineParams& params = {},
                                          const Image<float>* tone = nullptr);

/// The ink polygons of outline strokes as one drawing group (stroke_outline of each path, black).
DrawingGroup outline_group(const std::vector<OutlinePath>& outlines, const std::string& id = "outline");

/// The outline strokes grouped by the object they outline (index = object id, `objects` entries): each
/// path goes to the nearest surface (smallest canvas depth) among the 3 × 3 pixels around its middle
/// point; a path with no covered pixel there goes to object 0.
std::vector<std::vector<StrokePath>> outlines_by_object(const std::vector<OutlinePath>& outlines,
                                                        const Canvas& canvas, uint32_t objects);

}  // namespace relievo
