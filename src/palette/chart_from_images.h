// chart_from_images: a colour chart mined from pictures, as the paper's web-mined charts but from images on
// disk — every pixel counted in a CIELAB histogram (lab_histogram.h), the occupied bins clustered by
// weighted k-means (weighted_kmeans.h), each cluster centre a chart colour weighted by its share of the
// pixels.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/image.h"
#include "core/png.h"
#include "palette/color_chart.h"
#include "palette/lab_histogram.h"
#include "palette/weighted_kmeans.h"

namespace relievo {

struct ChartFromImagesParams {
  int colors = 8;                ///< chart colours N, [1, 256] (fewer when the images hold fewer colours)
  LabHistogramParams histogram;  ///< 32³ bins, pixels with alpha < 128 left out
  int max_iterations = 100;      ///< k-means iterations at most
  unsigned threads = 0;          ///< images histogrammed in parallel (0 = default thread count)
};

/// Diagnostics of a chart made from images.
struct ChartFromImagesReport {
  size_t images = 0;         ///< images read
  uint64_t pixels = 0;       ///< pixels counted
  size_t occupied_bins = 0;  ///< histogram bins clustered
  int iterations = 0;        ///< k-means iterations
  bool converged = false;
};

/// The chart of decoded images (8-bit sRGB RGBA). Same images, params and seed → same chart, whatever
/// the thread count. @throws InputError when no pixel is opaque enough or params are out of range.
ColorChart chart_from_images(const std::vector<Image<Rgba8>>& images, const ChartFromImagesParams& params,
                             uint64_t seed, ChartFromImagesReport* report = nullptr);

/// The image files a command line names: each path as given when it is a file; for a folder, its PNG and
/// JPEG files (.png, .jpg, .jpeg in any case, not recursive), sorted by name.
/// @throws InputError for a missing path or a folder without such files
std::vector<std::filesystem::path> image_files(const std::vector<std::filesystem::path>& paths);

/// The chart of image files, decoded one per worker at a time (PNG or JPEG through stb_image; at most
/// kMaxTextureSide on a side). The chart's source lists the files.
/// @throws InputError naming the first file (in the given order) that is missing, unreadable or
///         undecodable, or as chart_from_images
ColorChart chart_from_image_files(const std::vector<std::filesystem::path>& files,
                                  const ChartFromImagesParams& params, uint64_t seed,
                                  ChartFromImagesReport* report = nullptr);

}  // namespace relievo
