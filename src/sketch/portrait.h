// The portrait face template of the paper's §4 (Fig. 8): a local frame at the midpoint between the nose
// tip and the eyebrow centre carries six box frames — hair, face, eyebrows, eyes, nose, mouth — that give
// the nine regions hair, left eyebrow, right eyebrow, left eye, right eye, visor (the face), nose, mouth
// and the rest; an active contour (snake.h) then moves each region's border onto the picture's edges.
//
// Template coordinates: u = |nose tip − eyebrow centre| / brow_to_nose is the unit; t runs along the axis
// from the eyebrow centre towards the nose tip (down the face), s across it (to the picture's right when
// the face is upright); the origin is the midpoint, so the eyebrow centre is t = −k/2 and the nose tip
// t = +k/2. The template is thereby translated, rotated and scaled with the two points, as the paper's
// user transforms it. "Left" and "right" are the picture's sides (s < 0 and s > 0), not the sitter's.
//
// Frames (s range × t range), with k = brow_to_nose, e = −k/2 + brow_to_eyes the eye line:
//   face     ±face_width/2                         × [−k/2 − forehead, k/2 + nose_to_chin]
//   hair     ±hair_width/2                         × [−k/2 − forehead − hair_above, e]
//   eyebrows ±eyebrow_width/2 (gap eyebrow_gap)    × [e − eye_height/2 − brow_eye_gap − eyebrow_height,
//                                                     e − eye_height/2 − brow_eye_gap]
//   eyes     ±eye_width/2 (gap eye_gap)            × [e − eye_height/2, e + eye_height/2]
//   nose     ±nose_width/2                         × [e, k/2 + nose_below_tip]
//   mouth    ±mouth_width/2                        × k/2 + nose_to_mouth ± mouth_height/2
// Region shapes in their frames: the visor an egg (widest at the eye line, narrowing to the chin), the
// hair a crescent (the upper half of the ellipse standing on its frame's bottom, less the egg's upper
// half: its borders are the hair's outline and the hairline), eyebrows, eyes and mouth the ellipses
// inscribed in their boxes, the nose a keystone (a narrow bridge widening to the nostrils), the rest the
// whole picture. The hair frame is drawn larger than most hair: coming in from the plain background the
// snake meets the hair's outline first, where from inside the hair's own texture would hold it.
//
// The paper gives the ratios a = 2, b = 7, c = 50, d = 14, j = 22, k = 18, l = 4, m = 3, n = 16 but its
// figure, which says what each letter measures, is not legible; this library reads them as marked on
// FaceTemplate's fields, a reading under which they agree with a standard adult face (e.g. c/k = 2.8:
// face width 15 cm for a 5.4 cm brow-to-nose-tip distance; k − b + m = d: the nose frame is square). The
// fields without a letter are standard proportions (the face in thirds: forehead = k).
#pragma once

#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "core/image.h"
#include "sketch/regions.h"
#include "sketch/snake.h"

namespace relievo {

/// The two points that place the template, image pixels (x right, y down).
struct PortraitPoints {
  glm::vec2 nose_tip{0.0f};
  glm::vec2 eyebrow_centre{0.0f};  ///< midway between the eyebrows, at their height
};

/// The template's frame sizes in units u (see above). Letters: the paper's §4 defaults.
struct FaceTemplate {
  float brow_to_nose = 18.0f;   ///< k: eyebrow centre → nose tip (defines u)
  float face_width = 50.0f;     ///< c: the face frame's width
  float nose_to_chin = 22.0f;   ///< j: nose tip → chin, the face frame's bottom
  float brow_to_eyes = 7.0f;    ///< b: eyebrow centre → eye line, the eye frame's middle
  float eye_height = 4.0f;      ///< l: the eye frame's height
  float brow_eye_gap = 2.0f;    ///< a: from the eyebrow frame's bottom to the eye frame's top
  float nose_width = 14.0f;     ///< d: the nose frame's width
  float nose_below_tip = 3.0f;  ///< m: the nose frame reaches this far below the nose tip (nostrils)
  float mouth_width = 16.0f;    ///< n: the mouth frame's width
  float forehead = 18.0f;       ///< eyebrow centre → hairline, the face frame's top
  float hair_above = 20.0f;     ///< hairline → top of the hair (generous: the snake pulls it in)
  float hair_width = 76.0f;     ///< the hair frame's width (generous too)
  float eyebrow_height = 5.0f;  ///< the eyebrow frame's height
  float eyebrow_width = 40.0f;  ///< the eyebrow frame's width (both eyebrows)
  float eyebrow_gap = 6.0f;     ///< between the two eyebrows, across the axis
  float eye_width = 36.0f;      ///< the eye frame's width (both eyes)
  float eye_gap = 10.0f;        ///< between the two eyes (the bridge of the nose)
  float nose_to_mouth = 10.0f;  ///< nose tip → the mouth frame's middle
  float mouth_height = 7.0f;    ///< the mouth frame's height
};

/// Options of portrait_regions.
struct PortraitParams {
  PortraitPoints points;
  FaceTemplate face;
  bool refine = true;          ///< move each border onto the picture's edges with the snake
  bool rest = true;            ///< include the ninth region, the rest (the whole picture, listed first);
                               ///< false leaves the pixels outside the face and hair to the default region
  int points_per_region = 64;  ///< points of each template ellipse, egg and crescent (below 8: 8; the nose's
                               ///< keystone has its own 11) before the snake resamples
  /// The snake's α, β, γ, κ and iterations; portrait_regions sets sigmas {4u, 2u, u, u/2} (at least 1 px),
  /// spacing max(2, 0.75 u) px and each region's own max_displacement (the table below) itself.
  SnakeParams snake;
};

/// The template's nine regions (eight without PortraitParams::rest) in image pixels, unrefined, in
/// drawing order (a later region wins where they overlap): rest, visor, hair, left-eyebrow,
/// right-eyebrow, left-eye, right-eye, nose, mouth. Their settings follow the paper's §4–5 (hair,
/// eyebrows, mouth and clothes in 5B with coarse strokes; eyes, nose and visor in HB; small organs with
/// finer cells, large areas with larger ones):
///   region     pencil cell  density k1 k2   snake reach (u)
///   rest       5B     30    1       1  1    (not refined)
///   hair       5B     36    1.2     1  1.5  13
///   visor      HB     24    1       1  1    4
///   eyebrows   5B     15    1.5     1  2    1.5
///   eyes       HB     15    2       1  3    1.5
///   nose       HB     18    1       1  2    2
///   mouth      5B     15    1.5     1  2    2
/// Polygons may reach outside the picture (region_labels clips them).
/// @throws InputError when the points coincide or a template size is not finite and positive.
std::vector<SketchRegion> face_template(const PortraitPoints& points, int width, int height,
                                        const FaceTemplate& face = {}, bool rest = true,
                                        int points_per_region = 64);

/// face_template on the luminance's size, then (with refine) every region but the rest refined by
/// refine_contour on the luminance, each point kept within its region's reach of the template.
/// @param luminance  the picture's luminance, values in [0, 1], not empty
/// @throws InputError as face_template, or for an empty luminance.
std::vector<SketchRegion> portrait_regions(const Image<float>& luminance, const PortraitParams& params);

/// Parses the value of --portrait "NX,NY,EX,EY": the nose tip (NX, NY) and the eyebrow centre (EX, EY) in
/// image pixels, each a finite number inside [0, width] × [0, height], the nose at least 4 px below the
/// eyebrow centre (NY ≥ EY + 4).
/// @throws UsageError (one line naming --portrait and the fault) for anything else.
PortraitPoints parse_portrait_points(const std::string& value, int width, int height);

}  // namespace relievo
