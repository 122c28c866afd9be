// The hatching passes of a pen-and-ink texture: which line directions each pass hatches in every chart,
// which share of the target tone it carries and which layer its strokes go to.
#pragma once

#include <glm/glm.hpp>

#include <vector>

#include "canvas/canvas.h"
#include "mesh/mesh.h"
#include "penink/domain.h"
#include "penink/penink.h"
#include "penink/stretching.h"

namespace relievo {

/// What a pass does with the target tone T.
enum class PassTone {
  full,          ///< T
  crossed_share, ///< 1 − sqrt(1 − T): one of two crossing directions (together: T)
  cross_first,   ///< min(T, crosshatch_from)
  cross_second,  ///< what the first leaves: 1 − (1 − T) / (1 − min(T, crosshatch_from))
  grain,         ///< planks: T less the gaps' share, per board varied
  shadow,        ///< shadow_tone where the shadow mask is set
};

struct HatchPass {
  std::vector<glm::vec2> normals;  ///< per chart: unit normal of the lines in uv
  PassTone tone = PassTone::full;
  float thickness_max = 1.5f;  ///< θ̄ of this pass, pixels
  bool stipple = false;        ///< stipples instead of strokes
  bool grain = false;          ///< planks: broken wavy grain strokes and the board gaps
  bool indicated = false;      ///< subject to indication
  bool shadow = false;         ///< only where the shadow mask is set, into the shadow layer
};

/// Per chart, the uv direction of the strokes for `directions` u or v, or for principal the constant
/// direction closest (doubled-angle mean, sign-free) to the canvas principal_direction field turned back
/// into uv by each pixel's Jacobian; charts without a visible pixel get u.
std::vector<glm::vec2> stroke_directions(HatchDirections directions, const Canvas& canvas, const Mesh& mesh,
                                         const SurfaceDomain& domain, const std::vector<FaceFrame>& frames,
                                         const PixelProjection& projection);

/// The passes of params.texture (and a shadow pass when a mask is given), over the stroke directions
/// `along` (per chart, unit uv).
std::vector<HatchPass> hatch_passes(const PeninkParams& params, const std::vector<glm::vec2>& along,
                                    bool shadow_mask);

/// The tone a pass carries where the target tone is `tone` (shadow: where the mask is set).
float pass_tone(const HatchPass& pass, const PeninkParams& params, float tone);

}  // namespace relievo
