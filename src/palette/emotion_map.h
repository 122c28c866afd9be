// emotion_map: the paper's emotion map, on which a user shifts the tint of a chart toward a mood (its
// Figs. 16 and 17: the same flower "in energetic mood" and "in depressed mood"). Three axes, each an amount
// in [-1, 1] (0 = no shift); a shift acts on a colour's lightness L*, chroma C* and hue h in CIE LCh:
//
//   energetic (+) ↔ depressed (−)
//     energetic a > 0: C* × (1 + 0.8a); L* moves toward 65 by 0.3a of the way; h turns toward the warm
//                      anchor (50°, orange-red) by up to 8a degrees — vivid, clear colours
//     depressed d = −a > 0: C* × (1 − 0.7d); L* × (1 − 0.35d); h turns toward the cool anchor (250°, blue)
//                      by up to 20d degrees — dim, greyed, bluish colours
//   warm (+) ↔ cool (−)
//     h turns toward 50° (warm) or 250° (cool) by up to 40|a| degrees; L* and C* stay
//   soft (+) ↔ hard (−)   (the paper's map is 3D but names only the first axis; this third axis is the
//                          soft–hard axis of Kobayashi's Color Image Scale)
//     soft a > 0: L* moves toward 85 by 0.4a of the way; C* × (1 − 0.5a) — light, gentle tints
//     hard h = −a > 0: L* moves away from 50 (L* = 50 + (L* − 50)(1 + 0.6h)); C* × (1 + 0.3h) — contrast
//
// The axes apply in that order. "Turns toward an anchor by up to N degrees" takes the shorter way round and
// stops at the anchor. Every result is brought back into the sRGB gamut by lowering its chroma at the same
// L* and hue (fit_to_srgb_gamut), so a shift never changes lightness or hue to fit.
#pragma once

#include <string>
#include <vector>

#include "palette/color_chart.h"

namespace relievo {

/// A point on the emotion map: one amount per axis, each in [-1, 1].
struct Mood {
  float energetic = 0.0f;  ///< + energetic, − depressed
  float warm = 0.0f;       ///< + warm, − cool
  float soft = 0.0f;       ///< + soft, − hard
  bool neutral() const { return energetic == 0.0f && warm == 0.0f && soft == 0.0f; }
};

/// The colour shifted toward the mood (the rules above).
Lab shift_toward_mood(Lab color, const Mood& mood);

/// Every colour of the chart shifted (weights and names kept); the source notes the mood.
ColorChart shift_chart(const ColorChart& chart, const Mood& mood);

/// Parses the `--mood` values: "POLE:AMOUNT" with POLE one of energetic, depressed, warm, cool, soft, hard
/// and AMOUNT a number in [-1, 1] (a negative amount points to the opposite pole: "depressed:0.5" is
/// "energetic:-0.5"). Each axis may be named once.
/// @throws UsageError "--mood 'TEXT': <reason>"
Mood parse_moods(const std::vector<std::string>& values);

/// "energetic +0.60, warm −0.20" (the non-zero axes), or "neutral".
std::string mood_text(const Mood& mood);

}  // namespace relievo
