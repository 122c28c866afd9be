// depth_raster: the view depth of a mesh's nearest surface from any camera matrix (the canvas camera, a
// light), rendered by the CPU rasterizer of canvas/raster.h in fixed row bands, in parallel. Used by the
// outlines (which faces the canvas shows from their back) and by the shadow map.
#pragma once

#include <glm/glm.hpp>

#include "canvas/raster.h"
#include "core/image.h"
#include "mesh/mesh.h"

namespace relievo {

/// A width × height image of the view depth (distance along -z of `view`, camera units, interpolated
/// perspective-correctly) of the nearest fragment of `mesh`, +inf where no face covers the pixel centre.
/// Pixels follow camera.h (pixel centres at +0.5, y down). `projection` may be perspective or orthographic
/// (clip w = 1). The rows are rendered in a fixed number of bands whatever the thread count, so the image
/// is the same with any number of threads.
/// @param cull  faces discarded by their facing (CullMode::front keeps only the back faces)
/// @pre the mesh's indices are valid; width, height > 0
Image<float> render_view_depth(const Mesh& mesh, const glm::mat4& view, const glm::mat4& projection,
                               int width, int height, CullMode cull);

}  // namespace relievo
