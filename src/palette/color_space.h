// color_space: the colour maths of the palette stage — linear sRGB ↔ CIE XYZ ↔ CIELAB (D65 white), LCh
// (the polar form of Lab), the CIE76 and CIEDE2000 colour differences, and bringing a Lab colour into the
// sRGB gamut by lowering its chroma. Linear RGB is what every other stage holds (stroke and mesh colours);
// Lab is where the palette stage measures, clusters and shifts colours.
#pragma once

#include <glm/glm.hpp>

namespace relievo {

/// CIELAB (D65): x = L* in [0, 100], y = a*, z = b* (about ±128 for sRGB colours).
using Lab = glm::vec3;

/// Linear sRGB (IEC 61966-2-1 primaries, D65) → CIELAB. Values outside [0, 1] are converted as they are.
Lab lab_from_linear(glm::vec3 linear);
/// CIELAB → linear sRGB, unclamped (out-of-gamut colours give components outside [0, 1]).
glm::vec3 linear_from_lab(Lab lab);

/// Lightness, chroma and hue: x = L*, y = C* = |(a*, b*)|, z = h in degrees [0, 360).
using Lch = glm::vec3;
Lch lch_from_lab(Lab lab);
Lab lab_from_lch(Lch lch);

/// CIE76 colour difference: the Euclidean distance in Lab.
float delta_e76(Lab a, Lab b);
/// CIEDE2000 colour difference (Sharma, Wu & Dalal 2005; kL = kC = kH = 1).
float delta_e2000(Lab a, Lab b);

/// True when the Lab colour's linear sRGB lies in [0, 1]³ (within `tolerance`).
bool in_srgb_gamut(Lab lab, float tolerance = 1e-4f);
/// The colour itself when in gamut, else the same L* and hue with the largest chroma in gamut (bisection;
/// L* is clamped to [0, 100] first). The result's linear RGB is clamped to [0, 1].
Lab fit_to_srgb_gamut(Lab lab);

/// Linear RGB of a Lab colour brought into the gamut (fit_to_srgb_gamut), clamped to [0, 1]³.
glm::vec3 linear_in_gamut(Lab lab);

}  // namespace relievo
