// compose: lays the volumetric stroke meshes onto the canvas in painter's order and builds the combined
// height field of the relief (volumetric-strokes.txt §2.2: painters work from the outside in).
//
// Relief space (shared with StrokeMesh): x right, y up, z up out of the canvas, canvas width = 1, so a
// canvas of W×H pixels spans x ∈ [0, 1], y ∈ [0, H/W]. Canvas pixel (px, py) (origin top-left, y down)
// is relief (px / W, (H − py) / W).
#pragma once

#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
#include <span>
#include <vector>

#include "core/image.h"
#include "relief/stroke_mesh.h"

namespace relievo {

/// The canvas the strokes were painted on, in pixels.
struct CanvasSize {
  int width = 0;
  int height = 0;
};

struct ComposeParams {
  int resolution = 0;                           ///< height-field width in pixels; 0 = the canvas width.
                                                ///< The field's height follows the canvas aspect (rounded).
  bool pile = true;                             ///< a later stroke sits on the paint beneath it (its base
                                                ///< follows the height already there); false = every stroke
                                                ///< stands on the bare canvas (heights combine by max)
  glm::vec3 canvas_color{0.86f, 0.83f, 0.76f};  ///< linear RGB of unpainted canvas in Relief::color
  /// [0, 1], with pile: the share of the paint beneath (above the form base) a stroke rests on. 1 = on
  /// top of it all; less = the brush pushes wet paint aside, so a stack of n strokes stands about
  /// 1 / (1 − share) strokes high however many overlap, and the highest point is no outlier of the stacking.
  float pile_share = 1.0f;
  /// Relief units (canvas widths), ≥ 0: a stroke rests on the paint beneath averaged over a disc of this
  /// radius about each vertex, so it bridges the grooves of the marks under it the same way at any
  /// resolution; 0 = the field at the vertex.
  float lift_radius = 0.0f;
};

struct ComposeReport {
  size_t meshes = 0;          ///< stroke meshes placed
  size_t vertices = 0;        ///< over all placed meshes
  size_t triangles = 0;       ///< over all placed meshes
  size_t painted_pixels = 0;  ///< height-field pixels covered by at least one stroke
  float height_mean = 0.0f;   ///< mean of the height field over painted pixels, relief units
  float height_max = 0.0f;    ///< maximum of the height field (form base and strokes), relief units
  float form_max = 0.0f;      ///< maximum of the form base (0 without one), relief units
  float strokes_mean = 0.0f;  ///< mean over painted pixels of the paint above the base (height − base)
  float strokes_max = 0.0f;   ///< maximum over painted pixels of the paint above the base
  double ms = 0.0;            ///< wall time of compose
};

/// The composed relief: placed meshes and the combined height field.
struct Relief {
  std::vector<StrokeMesh> meshes;  ///< the input meshes in painter's order, z lifted onto the paint beneath
  std::vector<uint32_t> order;     ///< order[k] = index in the input of meshes[k]
  /// Height field, W'×H' (W' = resolution), relief units, ≥ 0 (0 = bare canvas). Pixel (i, j) (origin
  /// top-left) has its centre at relief (pixel_to_relief({i + 0.5, j + 0.5})); the value there is the
  /// highest placed-mesh surface over that point.
  Image<float> height;
  /// The form base under the strokes at the same pixels (bilinear from the base given to compose), relief
  /// units; empty when compose had no base (the bare canvas at 0).
  Image<float> base;
  Image<glm::vec3> color;  ///< linear RGB of the top-most paint at each pixel centre (canvas colour if none)
  Image<uint8_t> painted;  ///< 1 where a stroke covers the pixel centre
  /// Unit direction of the top-most paint's stroke at each pixel centre, image axes (x right, rows down);
  /// zero where unpainted or where that mesh carries no footprints.
  Image<glm::vec2> direction;
  float cell = 0.0f;       ///< relief units per height-field pixel (1 / W')
  float aspect = 0.0f;     ///< relief-space canvas height (canvas H / W); the canvas spans [0,1]×[0,aspect]
  ComposeReport report;

  /// Relief-space xy of a continuous height-field pixel position (pixel (i, j) spans [i, i+1]×[j, j+1]).
  glm::vec2 pixel_to_relief(glm::vec2 pixel) const { return {pixel.x * cell, aspect - pixel.y * cell}; }
  /// The continuous height-field pixel position of a relief-space point.
  glm::vec2 relief_to_pixel(glm::vec2 relief) const { return {relief.x / cell, (aspect - relief.y) / cell}; }
};

/// The painter's order: indices of `meshes` sorted by depth layer, farthest first (so nearer surfaces are
/// painted over farther ones), then by weight, heaviest (closest to a silhouette, the outside) first; ties
/// by group, then by input index, so the order is total and deterministic.
std::vector<uint32_t> painters_order(std::span<const StrokeMesh> meshes);

/// Places every mesh in painter's order. The height field starts as the form base (`base`, when given:
/// a height image in relief units spanning the canvas rectangle, e.g. the canvas-sized form_base result,
/// sampled bilinearly at the field's pixel centres) or as the bare canvas at 0. With params.pile, each
/// vertex of a mesh is lifted by the height field left by the base and the meshes before it (bilinear at
/// the vertex; the paint above the base counts by params.pile_share), so impasto piles up; without, by
/// the base alone. Its normal is tilted by the slope ∇b of
/// what it was lifted onto (exact for a height-field surface: n' ∝ (n.xy − ∇b·n.z, n.z)). The mesh is
/// then rasterized into the field at the pixel centres it covers (the canvas rasterizer, raster.h,
/// orthographic from +z), keeping the maximum height and the top-most paint's colour. A mesh with
/// footprints carries brush marks (relief/bristles.h): at each pixel its own height (above what it stands
/// on) and colour are those of brush_sample on the footprint under the pixel (chosen among its triangle's
/// vertices' footprints). Meshes outside the canvas are clipped, not rejected.
/// @throws InputError when canvas is empty, the base is empty or not finite and >= 0, or a mesh's arrays
///         disagree in size or index out of range, or params.pile_share is outside [0, 1] or
///         params.lift_radius negative or not finite.
Relief compose(std::span<const StrokeMesh> meshes, CanvasSize canvas, const ComposeParams& params = {},
               const Image<float>* base = nullptr);
/// The same, moving the meshes into the result instead of copying them (`meshes` is left empty).
Relief compose(std::vector<StrokeMesh>&& meshes, CanvasSize canvas, const ComposeParams& params = {},
               const Image<float>* base = nullptr);

/// The height of a placed mesh's surface over relief point xy (barycentric interpolation in the triangle
/// containing xy, the highest when several do), or a negative value when no triangle contains it.
/// Brute force over the triangles: for tests and probes, not for bulk use.
float surface_height(const StrokeMesh& mesh, glm::vec2 xy);

}  // namespace relievo
