// Pencil and paper (Wang et al., §2, after Sousa & Buchanan's observational model): pencils from 9H
// (hardest) to 8B (softest) as graphite / clay / wax mixtures; a contact polygon at the tip with a
// pressure distribution; graphite density in fractional units placed by conditional probability (5.72:
// five points surely, a sixth with p = 0.72); a seeded paper height field whose ridges catch graphite;
// overlaid strokes adding their densities (I_S = I_A + I_B); wiping (a low-pass blend, weighted
// bilinearly, in a square around the contact point); and the intensity rule that mixes the source tone
// with an artificial light by the stroke's angle.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "core/image.h"

namespace relievo {

/// Number of pencil grades: 9H … H (0 … 8), F (9), HB (10), B … 8B (11 … 18).
inline constexpr int kPencilGrades = 19;

/// One pencil: its lead's mixture and what follows from it.
struct Pencil {
  int grade = 10;          ///< 0 = 9H … 18 = 8B
  float graphite = 0.68f;  ///< share of graphite in the lead (9H 0.41 … 8B 0.90)
  float clay = 0.26f;      ///< share of clay (9H 0.53 … 8B 0.05); wax is the rest
  float deposit = 0.5f;    ///< graphite one point of the tip leaves at full pressure (density units)
  float reach = 0.55f;     ///< how deep into the paper's valleys the lead reaches at full pressure, [0, 1]
  float tip = 1.0f;        ///< tip size relative to the sketch's tip radius (hard leads keep a finer point)
};

/// The name of grade 0 … 18 (the inverse of regions.h's pencil_grade).
std::string pencil_name(int grade);
/// The pencil of a grade (clamped to [0, 18]): the mixture interpolated between 9H and 8B.
Pencil pencil_of(int grade);

/// The paper: a procedural height field (value noise in three octaves, fibres slightly stretched
/// along x).
struct PaperParams {
  float grain = 1.2f;  ///< spacing of the finest octave, pixels, in [0.5, 16]
  float roughness =
      0.6f;  ///< contrast of the height field, [0, 1] (0: flat paper that takes graphite evenly)
};

/// Paper heights in [0, 1] (1 = ridge), the same for a seed at any thread count.
Image<float> paper_height(int width, int height, const PaperParams& params, uint64_t seed);

/// How one stroke is drawn.
struct StrokeInk {
  int grade = 10;         ///< pencil grade
  float density = 4.0f;   ///< graphite points per tip stamp, fractional (>= 0)
  float pressure = 1.0f;  ///< peak pressure, (0, 1]
};

/// Drawing parameters shared by every stroke.
/// The optional `follow` image of deposit_strokes holds per pixel the graphite share the tone there
/// wants; each stamp's density is the stroke's times follow(stamp) / follow(stroke's middle), clamped
/// to [0, 1.5], so a stroke lightens where it leaves its tone (crossing into a highlight) and edges stay
/// crisp.
struct PencilParams {
  float tip = 0.9f;           ///< radius of the tip's contact polygon, pixels, in [0.3, 16]
  float spacing = 0.5f;       ///< distance between tip stamps along a stroke, in tip radii, (0, 4]
  float taper_start = 0.15f;  ///< share of a stroke over which the pressure rises, [0, 1]
  float taper_end = 0.35f;    ///< share over which it decays at the end, [0, 1]
};

/// The graphite density every stroke leaves on the paper, overlaid strokes adding up. Stroke k uses the
/// random stream k of `seed`; sums are exact (fixed point, 1/65536), so the result does not depend on
/// the order or the threads. `paper` gives the heights (its size is the picture's).
/// @throws InputError when strokes and inks differ in number or a parameter lies outside its range.
Image<float> deposit_strokes(const std::vector<std::vector<glm::vec2>>& strokes,
                             const std::vector<StrokeInk>& inks, const Image<float>& paper,
                             const PencilParams& params, uint64_t seed, const Image<float>* follow = nullptr,
                             size_t* points = nullptr);

/// Wipes graphite with a finger or a stump at each contact point, in order: inside the square of half
/// side `radius` the density moves toward its 5 × 5 low-pass by `amount` times the bilinear tent
/// weight (1 − |dx|/r)(1 − |dy|/r), so the wiped patch blends into its surroundings.
void wipe(Image<float>* graphite, const std::vector<glm::vec2>& contacts, float radius, float amount);

/// The artificial light of §3.4.
struct LightParams {
  float light = 0.48f;  ///< I_light, the artificial light's intensity, [0, 1] (the paper's 122 / 255)
  float shape = 1.8f;   ///< w, the shape of the intensity curve over the stroke angle, [0, 10]
  float blend = 0.85f;  ///< β, the share of the source intensity, [0, 1]
};

/// A stroke's intensity: I = (1 − β) · I_light · (w + |cos α|) / (1 + w) + β · I_o, α the angle between
/// the stroke and the y axis, I_o the source intensity under it (all intensities in [0, 1]).
float stroke_intensity(float source, float alpha, const LightParams& params);

/// The picture on the paper: (0.94 + 0.06 · height) · exp(−graphite), in [0, 1] (1 white).
Image<float> paper_picture(const Image<float>& graphite, const Image<float>& paper);

}  // namespace relievo
