// render_outline: the source model drawn with the inverted hull on the CPU rasterizer (outline.png;
// adaptive-stylization-vertex-attributes.txt §3): pass 1 the extruded hull's back faces in the outline
// colour, pass 2 the model's front faces toon-shaded — the maths of render/shading.h (formula 3) that the
// viewer's outline shaders use.
#pragma once

#include <cstddef>
#include <glm/glm.hpp>

#include "canvas/camera.h"
#include "core/image.h"
#include "core/png.h"
#include "mesh/mesh.h"
#include "render/inverted_hull.h"

namespace relievo {

struct OutlineRenderParams {
  HullParams hull;                          ///< widths and the constant-width option
  bool silhouette_only = false;             ///< pass 1 without depth test or write: outer silhouette only
  glm::vec3 outline_color{0.0f};            ///< linear RGB of the outline
  glm::vec3 base_color{0.9f, 0.9f, 0.88f};  ///< linear RGB of the toon-shaded surface
  int bands = 3;                            ///< toon bands, ≥ 2
  float ambient = 0.35f;                    ///< light of the darkest band, in [0, 1]
  glm::vec3 light_direction{-0.4f, 0.6f, 0.7f};  ///< view space, toward the light (normalised here)
  glm::vec3 background{1.0f};                    ///< linear RGB
};

struct OutlineRenderReport {
  size_t outline_pixels = 0;  ///< pixels showing the hull
  size_t surface_pixels = 0;  ///< pixels showing the model
  double ms = 0.0;
};

struct OutlineRender {
  Image<Rgb8> image;  ///< camera.width × camera.height, sRGB-encoded
  OutlineRenderReport report;
};

/// Renders the model with its outline through `camera` (e.g. CanvasResult::camera).
/// @throws InputError for an empty mesh, bad indices, bands < 2 or a non-positive camera size.
OutlineRender render_outline(const Mesh& mesh, const Camera& camera, const OutlineRenderParams& params = {});

}  // namespace relievo
