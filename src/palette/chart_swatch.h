// chart_swatch: a picture of a colour chart (`relievo palette --swatch FILE.png`): a strip of its colours,
// each as wide as its weight (at least a quarter of an equal share), above a scatter of the colours in
// the CIELAB a*–b* plane (a* right, b* up, ±100), each a disc whose area follows its weight, drawn
// lightest last.
#pragma once

#include "core/image.h"
#include "core/png.h"
#include "palette/color_chart.h"

namespace relievo {

/// A width × height picture of the chart (strip: the top 40 %). Needs width, height ≥ 16.
/// @throws InputError for an empty chart or a smaller size
Image<Rgb8> chart_swatch(const ColorChart& chart, int width = 640, int height = 400);

}  // namespace relievo
