// Canvas: the G-buffer the rasterizer fills and the stroke stages read. Plain data, W×H layers, pixel
// units, origin top-left.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>

#include "core/image.h"

namespace relievo {

/// Object id of pixels no object covers.
inline constexpr int32_t kBackground = -1;

struct Canvas {
  int width = 0;
  int height = 0;
  Image<glm::vec3> shade;                ///< the canvas light on the form: ambient + Lambert, grey, linear
  Image<glm::vec3> albedo;               ///< the appearance: base colour (texture, material, base colour or
                                         ///< vertex colour, see AlbedoSource), linear RGB
  Image<glm::vec3> target;               ///< what a painter paints: albedo × shade, linear RGB
  Image<glm::vec3> normal;               ///< unit view-space normal (zero on background)
  Image<float> depth;                    ///< view-space distance along -z (camera units); +inf on background
  Image<float> detail;                   ///< interpolated red channel in [0, 1]; 0 on background
  Image<int32_t> object_id;              ///< object index, kBackground where nothing is drawn
  Image<uint8_t> silhouette;             ///< 1 on silhouette pixels (coverage boundary, depth discontinuity)
  Image<float> silhouette_distance;      ///< Euclidean distance (pixels) to the nearest silhouette pixel
  Image<glm::vec2> distance_gradient;    ///< unit gradient of silhouette_distance (zero where undefined)
  Image<glm::vec2> tangent;              ///< unit contour tangent: the gradient turned 90° (zero where undefined)
  Image<glm::vec2> principal_direction;  ///< optional: projected principal curvature direction (unit, canvas space;
                                         ///< sign-free); empty unless directions were given to the render
  Image<int32_t> face;                   ///< optional (CanvasParams::surface_layers): the visible triangle's index,
                                         ///< -1 on background; empty otherwise
  Image<glm::vec3> barycentric;          ///< optional, with `face`: perspective-correct weights of that
                                         ///< triangle's corners at the pixel centre (sum 1); empty otherwise

  bool covered(int x, int y) const { return object_id(x, y) != kBackground; }
};

}  // namespace relievo
