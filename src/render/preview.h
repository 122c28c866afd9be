// render_preview: the headless relit preview of the relief maps (preview.png, volumetric-strokes.txt §4):
// the relief seen from straight above, one map texel per pixel, lit by a point light with Lambert +
// Blinn-Phong by material and height-field self-shadowing — the maths of render/shading.h, which the
// viewer's relief shader matches. turntable_lights gives the light positions of a relit sequence with the
// light circling the canvas (the paper's Figs. 21–22).
#pragma once

#include <cstddef>
#include <glm/glm.hpp>
#include <vector>

#include "compose/bake.h"
#include "core/image.h"
#include "core/png.h"
#include "render/shading.h"

namespace relievo {

struct PreviewParams {
  glm::vec3 light{-0.1f, 1.0f, 0.6f};  ///< point light, relief space (canvas width = 1; z above the canvas)
  bool self_shadowing = true;          ///< ray march toward the light (shading.h, formula 2)
  int shadow_max = 256;                ///< upper bound of shadow-march steps, ≥ 1 (the viewer's loop limit)
  float light_size = 0.12f;            ///< the light's angular radius as a slope (tan, ≥ 0): occluders are
                                       ///< low-passed over their penumbra (shading.h, formula 2b), so the
                                       ///< shadow of a smooth rim stays smooth whatever strokes lie on it;
                                       ///< 0 = a point light (formula 2, as the viewer draws)
};

struct PreviewReport {
  size_t shadowed_pixels = 0;  ///< texels facing the light but in shadow
  double ms = 0.0;
};

struct Preview {
  Image<Rgb8> image;  ///< sRGB-encoded, the maps' size
  PreviewReport report;
};

/// Renders the preview. Deterministic; parallel over rows.
/// @throws InputError when the maps are empty, shadow_max < 1 or light_size is negative or not finite.
Preview render_preview(const ReliefMaps& maps, const Material& material, const PreviewParams& params = {});

/// The relief-space light position for an offset from the canvas centre (0.5, aspect / 2, 0), in canvas
/// widths: the meaning of `relievo generate --light x,y,z`.
glm::vec3 light_from_offset(glm::vec3 offset, float aspect);

/// `frames` light positions circling the canvas centre at the height and horizontal distance of `light`,
/// starting at `light` itself and turning counter-clockwise seen from above (frame k at k · 360° / frames).
/// A light straight above the centre circles at a horizontal distance of 0.5, starting at +x.
std::vector<glm::vec3> turntable_lights(glm::vec3 light, float aspect, int frames);

}  // namespace relievo
