// LabHistogram: the colours of images counted in CIELAB bins (sRGB decoded to linear, then Lab D65). Each
// bin keeps its pixel count and the sum of its pixels' Lab values, so a bin stands for the mean colour of
// its pixels, not its centre: an image of a few flat colours gives those colours exactly.
#pragma once

#include <cstdint>
#include <vector>

#include "core/image.h"
#include "core/png.h"
#include "palette/color_space.h"

namespace relievo {

struct LabHistogramParams {
  int bins = 32;            ///< bins per axis: L* over [0, 100], a* and b* over [-128, 128]; [2, 256]
  uint8_t min_alpha = 128;  ///< pixels with less alpha are left out (transparent background)
};

/// A bins³ histogram over CIELAB.
class LabHistogram {
 public:
  /// @throws InputError when params.bins lies outside [2, 256]
  explicit LabHistogram(const LabHistogramParams& params = {});

  /// Counts every pixel of an 8-bit sRGB RGBA image with alpha ≥ min_alpha.
  void add(const Image<Rgba8>& image);
  /// Adds another histogram of the same bin count (merging per-image histograms in a fixed order keeps
  /// the sums independent of the thread count).
  void merge(const LabHistogram& other);

  /// The occupied bins: their mean Lab colours and pixel counts, in bin order.
  struct Occupied {
    std::vector<Lab> colors;
    std::vector<double> counts;
  };
  Occupied occupied() const;

  uint64_t pixels() const { return pixels_; }  ///< pixels counted
  int bins() const { return bins_; }

 private:
  int bins_;
  uint8_t min_alpha_;
  uint64_t pixels_ = 0;
  std::vector<uint64_t> counts_;
  std::vector<glm::dvec3> sums_;
};

}  // namespace relievo
