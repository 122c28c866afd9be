// ColorChart: a palette of colours with weights, the plain data the palette stage passes along, and its
// JSON file (`relievo palette -o chart.json`, `relievo generate --palette chart.json`).
//
// Chart JSON, version 1:
//   {"format": "relievo-color-chart", "version": 1,
//    "name": "monet",                        // optional: a short name (the keyword of a built-in chart)
//    "source": "built-in chart ...",         // optional: where the colours came from (images, table, mood)
//    "colors": [                             // 1 to 256 entries, heaviest first when written
//      {"srgb": "#f4f1e8",                   // 8-bit sRGB as #rrggbb
//       "lab": [96.0, 0.1, 3.5],             // optional: CIELAB (D65); when present it is the colour
//       "weight": 0.25,                      // optional (default 1): share, ≥ 0 (normalised; all 0: equal)
//       "name": "lead white"}]}              // optional: what the colour is
// A colour needs "srgb" or "lab" (lab wins when both are given: it keeps the exact cluster centre of a
// chart made from images). Unknown keys are errors, as are Lab values outside L* [0, 100], a*/b* [-200,
// 200] and weights that are negative or not finite.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "palette/color_space.h"

namespace relievo {

/// One colour of a chart.
struct ChartColor {
  Lab lab{0.0f};        ///< CIELAB (D65)
  float weight = 1.0f;  ///< share of the chart (normalised to sum 1 by make_chart and chart_from_json)
  std::string name;     ///< optional: what it is (a pigment name in the built-in charts)
  bool enabled = true;  ///< false: left out of the matching (the viewer's toggles; not in chart files)
};

/// A named palette.
struct ColorChart {
  std::string name;                ///< short name ("monet", a file's stem, ...)
  std::string source;              ///< where the colours came from
  std::vector<ChartColor> colors;  ///< empty = no chart
  bool empty() const { return colors.empty(); }
};

/// The chart file's format tag and version.
inline constexpr const char* kChartFormat = "relievo-color-chart";
inline constexpr int kChartVersion = 1;
/// The most colours a chart may hold.
inline constexpr size_t kMaxChartColors = 256;

/// "#rrggbb" of a linear RGB colour (sRGB-encoded, rounded, clamped).
std::string srgb_hex(glm::vec3 linear);
/// Parses "#rrggbb" (case-insensitive) to linear RGB; false on any other text.
bool parse_srgb_hex(const std::string& text, glm::vec3* linear);

/// Normalises the weights to sum 1 (all equal when they sum to 0).
void normalize_weights(ColorChart* chart);

/// The chart as JSON (the layout above; Lab rounded to 4 decimals, weights to 6).
nlohmann::json chart_to_json(const ColorChart& chart);
/// Reads a chart from JSON. @param source  names the input in errors
/// @throws InputError "<source>: <key path>: <reason>"
ColorChart chart_from_json(const nlohmann::json& json, const std::string& source);

/// Reads a chart file. @throws InputError for a missing, unreadable or malformed file.
ColorChart read_chart(const std::filesystem::path& path);
/// Writes a chart file atomically. @throws IoError.
void write_chart(const std::filesystem::path& path, const ColorChart& chart);

}  // namespace relievo
