// form_agreement: how well a relief's height follows the model's shape — the score that judges a form
// base (and a finished relief, strokes included) against the canvas it came from.
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/image.h"

namespace relievo {

struct AgreementParams {
  float blur_sigma = 8.0f;       ///< σ (pixels) of the Gaussian that smooths the height first, so strokes
                                 ///< on top of a form do not decide its direction; 0 = no blur
  float step_threshold = 0.05f;  ///< relative depth jump that is an occlusion step (as FormParams)
};

struct Agreement {
  double gradient_cosine = 0.0;  ///< |∇N|-weighted mean of cos∠(∇H_blurred, ∇N), in [−1, 1]
  double spearman = 0.0;         ///< Spearman rank correlation of H with N over the covered pixels, [−1, 1]
  size_t gradient_pixels = 0;    ///< pixels that entered the cosine
  size_t covered_pixels = 0;     ///< pixels that entered the rank correlation
};

/// Compares a height image H with the nearness N = −depth of the canvas it was made from.
///   Cosine: H is blurred with a Gaussian of σ = blur_sigma over the covered pixels only (normalised
///   convolution, so the background's zeros do not tilt the rim); the gradients of the blurred H and of N
///   are central differences at the pixels whose four neighbours are covered, carry the same object id
///   and are no depth step (the surface is continuous there); the score is Σ |∇N| cos / Σ |∇N|, where a
///   flat H (zero gradient) counts as cos = 0. 1: H rises wherever the model comes nearer; −1: inverted.
///   Rank correlation: Pearson correlation of the ranks (ties get their mean rank) of H and N over the
///   covered pixels; 0 when either is constant there.
/// @param height     W×H heights (any unit)
/// @param depth      W×H view depth, finite and > 0 on covered pixels
/// @param object_id  W×H object index; negative = not covered
/// @throws InputError when the sizes differ or are zero, a covered pixel's depth or height is not finite,
///         blur_sigma is negative or step_threshold not positive.
Agreement form_agreement(const Image<float>& height, const Image<float>& depth,
                         const Image<int32_t>& object_id, const AgreementParams& params = {});

}  // namespace relievo
