// shadow_map: cast shadows for pen-and-ink drawings (Winkenbach & Salesin 1996, §3.4). The paper clips
// shadow strokes in a second pass against a planar map seen from the light; here the light's view is a
// depth map (Williams 1978, the paper's own inspiration) rendered by the CPU rasterizer, every canvas
// pixel's surface point is tested against it, and strokes are cut where the resulting mask changes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
#include <optional>
#include <vector>

#include "canvas/camera.h"
#include "canvas/canvas.h"
#include "core/image.h"
#include "mesh/mesh.h"
#include "vector/drawing.h"

namespace relievo {

struct ShadowParams {
  /// The light, as CanvasParams has it (canvas_light in canvas/render_canvas.h): a view-space point
  /// light position (camera units), or with directional_light the view-space direction toward the light;
  /// unset: the canvas's default key light. Pass the canvas's own values to shadow what it shades.
  std::optional<glm::vec3> light_position;
  bool directional_light = false;
  int resolution = 0;          ///< side of the square depth map, pixels; 0: the canvas's larger side,
                               ///< at most 4096; else in [16, 8192]
  float constant_bias = 1.5f;  ///< depth bias, in map texels (their world size at the point)
  float slope_bias = 1.0f;  ///< further bias per unit tan θ (θ between the normal and the light, tan ≤ 10)
  bool attached = true;     ///< surfaces turned away from the light (N·L ≤ 0) count as shadowed too
};

/// What shadow_mask found.
struct ShadowResult {
  Image<uint8_t> mask;         ///< canvas-sized, 1 where the pixel's surface is in shadow, 0 elsewhere
                               ///< (background 0)
  size_t shadowed_pixels = 0;  ///< pixels set in mask
  int map_size = 0;            ///< side of the depth map used, pixels
  bool light_inside = false;   ///< a point light inside the model's bounding sphere: the map's 150° cone
                               ///< covers only part of the model, points outside it count as lit
};

/// The shadow mask of a canvas: the mesh's depth seen from the light (perspective for a point light,
/// orthographic for a directional one, framing the mesh's bounding sphere), then for every covered canvas
/// pixel the surface point reconstructed from the canvas depth and the camera, tested against the map
/// with a slope-scaled bias over the 2×2 nearest texels (shadowed where their bilinear vote is at least
/// one half). The rows are tested in parallel; the result does not depend on the thread count.
/// @param canvas  the G-buffer (object_id, depth, normal are read)
/// @param camera  its camera (CanvasResult::camera)
/// @throws InputError when the canvas and camera sizes differ, a parameter is out of range, or the mesh is
///         empty; a directional light of zero length
ShadowResult shadow_mask(const Canvas& canvas, const Camera& camera, const Mesh& mesh,
                         const ShadowParams& params = {});

/// Cuts strokes where they cross the boundary of a mask (1 inside), keeping the parts inside
/// (keep_inside) or outside. The mask is read bilinearly as a field in [0, 1] with its boundary at 1/2,
/// so cuts fall between pixel centres on a smooth curve rather than on pixel steps: every segment is
/// sampled at most half a pixel apart and each change found by bisection (1/1000 px). Widths are
/// interpolated at the cuts. Pieces come in stroke order; parallel over strokes, deterministic.
/// @pre every stroke has one width per point
std::vector<StrokePath> clip_to_mask(const std::vector<StrokePath>& strokes, const Image<uint8_t>& mask,
                                     bool keep_inside);

}  // namespace relievo
