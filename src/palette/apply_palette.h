// apply_palette: the chart controlling the colours on the canvas. After the strokes are shaped, every
// stroke colour (and every group's mean colour, the fallback of its mesh) is replaced by its nearest chart
// colour — nearest by CIEDE2000 in CIELAB — shifted toward the mood on the emotion map (emotion_map.h);
// `blend` keeps a share of the sampled colour, mixed in linear RGB:
//
//   colour = (1 − blend) · chart_colour + blend · sampled_colour
//
// Matching uses the chart as given and paints with its mood-shifted twin, so a mood changes the tint and
// leaves the same stroke on the same chart entry. Without a chart a mood shifts the sampled colours
// themselves (as they do when every chart colour is disabled). With blend 0 every stroke and group colour
// is exactly the linear RGB of an enabled, shifted chart colour.
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "palette/color_chart.h"
#include "palette/emotion_map.h"
#include "strokes/make_strokes.h"

namespace relievo {

/// The palette parameters of a run (`generate --palette --mood --palette-blend`, the config's "palette").
struct PaletteParams {
  std::string chart;   ///< "" = none; a built-in chart keyword (builtin_charts.h) or a chart JSON file
  Mood mood;           ///< shift of the chart's colours (of the sampled colours when there is no chart)
  float blend = 0.0f;  ///< share of the sampled colour kept, [0, 1]
  /// The chart `chart` names, read by resolve_palette; when empty apply_palette reads it itself.
  ColorChart colors;
  /// True when the run maps or shifts colours at all (otherwise the strokes stay exactly as sampled).
  bool active() const { return !chart.empty() || !colors.empty() || !mood.neutral(); }
};

/// The chart a `chart` value names: a built-in keyword when is_builtin_chart says so, else a file.
/// @throws InputError for an unreadable or malformed file
ColorChart load_chart_source(const std::string& chart);

/// Fills params->colors from params->chart when it is named and not yet read. @throws as load_chart_source
void resolve_palette(PaletteParams* params);

/// What apply_palette did.
struct PaletteReport {
  bool applied = false;
  ColorChart chart;                ///< the chart painted with (after the mood); empty for a mood alone
  std::vector<size_t> uses;        ///< strokes mapped to each chart colour
  size_t strokes = 0, groups = 0;  ///< colours replaced
  double mean_delta_e = 0.0;       ///< mean CIEDE2000 from a sampled stroke colour to its chart colour
};

/// Maps the strokes' and groups' colours onto the chart (the rules above). Does nothing when
/// !params.active(). @throws InputError when params.blend is outside [0, 1] or the chart cannot be read
PaletteReport apply_palette(const PaletteParams& params, StrokeSet* strokes);

/// report.json's "palette": {"chart", "source", "colors": chart_to_json's list, "uses", "mood": {"energetic",
/// "warm", "soft"}, "blend", "distance": "CIEDE2000", "strokes", "groups", "mean_delta_e"}.
nlohmann::json palette_report_json(const PaletteParams& params, const PaletteReport& report);

}  // namespace relievo
