// The whole sketch of a bundled photograph: its blurred tone follows the blurred source (Spearman rank
// correlation) and its dark marks run along the source's strong edges.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <vector>

#include "core/blur.h"
#include "core/file_io.h"
#include "mesh/texture.h"
#include "sketch/sketch.h"

namespace relievo {
namespace {

Image<float> photo(const std::string& name) {
  const std::vector<uint8_t> bytes = read_file(std::string(RELIEVO_SOURCE_DIR) + "/models/photos/" + name);
  const DecodedTexture decoded = decode_texture(bytes.data(), bytes.size());
  EXPECT_TRUE(decoded.ok()) << decoded.problem;
  return luminance_of(decoded.image);
}

std::vector<double> ranks(const std::vector<float>& values) {
  std::vector<size_t> order(values.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return values[a] < values[b]; });
  std::vector<double> rank(values.size());
  for (size_t i = 0; i < order.size();) {  // ties share their mean rank
    size_t j = i;
    while (j + 1 < order.size() && values[order[j + 1]] == values[order[i]]) ++j;
    for (size_t k = i; k <= j; ++k) rank[order[k]] = 0.5 * double(i + j);
    i = j + 1;
  }
  return rank;
}

double spearman(const std::vector<float>& a, const std::vector<float>& b) {
  const std::vector<double> ra = ranks(a), rb = ranks(b);
  const double n = double(ra.size()), mean = 0.5 * (n - 1.0);
  double ab = 0.0, aa = 0.0, bb = 0.0;
  for (size_t i = 0; i < ra.size(); ++i) {
    ab += (ra[i] - mean) * (rb[i] - mean);
    aa += (ra[i] - mean) * (ra[i] - mean);
    bb += (rb[i] - mean) * (rb[i] - mean);
  }
  return ab / std::sqrt(aa * bb);
}

// Samples every 4th pixel of both images blurred with σ = 6 px (beyond the hatching's scale).
double tone_correlation(const Image<float>& a, const Image<float>& b) {
  const Image<float> ba = gaussian_blur(a, 6.0f), bb = gaussian_blur(b, 6.0f);
  std::vector<float> va, vb;
  for (int y = 8; y < a.height - 8; y += 4)
    for (int x = 8; x < a.width - 8; x += 4) {
      va.push_back(ba(x, y));
      vb.push_back(bb(x, y));
    }
  return spearman(va, vb);
}

// Mean cos² of the angle between the source gradient and the dominant gradient orientation of the
// sketch around it (the direction across its marks), over the 4% strongest source edges: 1 when every
// mark runs along the edge, 0 when across, 0.5 for isotropic marks.
double edge_alignment(const Image<float>& source, const Image<float>& sketch) {
  const int w = source.width, h = source.height;
  const Image<float> s = gaussian_blur(source, 1.5f);
  Image<float> xx(w, h), xy(w, h), yy(w, h), magnitude(w, h);
  Image<glm::vec2> gradient(w, h);
  for (int y = 1; y < h - 1; ++y)
    for (int x = 1; x < w - 1; ++x) {
      const glm::vec2 g(sketch(x + 1, y) - sketch(x - 1, y), sketch(x, y + 1) - sketch(x, y - 1));
      xx(x, y) = g.x * g.x;
      xy(x, y) = g.x * g.y;
      yy(x, y) = g.y * g.y;
      gradient(x, y) = glm::vec2(s(x + 1, y) - s(x - 1, y), s(x, y + 1) - s(x, y - 1));
      magnitude(x, y) = glm::length(gradient(x, y));
    }
  const Image<float> txx = gaussian_blur(xx, 3.0f), txy = gaussian_blur(xy, 3.0f),
                     tyy = gaussian_blur(yy, 3.0f);
  std::vector<float> sorted = magnitude.pixels;
  std::sort(sorted.begin(), sorted.end());
  const float strong = sorted[size_t(0.96 * double(sorted.size()))];
  double sum = 0.0;
  size_t n = 0;
  for (int y = 8; y < h - 8; ++y)
    for (int x = 8; x < w - 8; ++x) {
      if (magnitude(x, y) < strong || !(magnitude(x, y) > 0.0f)) continue;
      const float angle = 0.5f * std::atan2(2.0f * txy(x, y), txx(x, y) - tyy(x, y));
      const glm::vec2 across(std::cos(angle), std::sin(angle));
      const glm::vec2 g = glm::normalize(gradient(x, y));
      sum += double(glm::dot(across, g) * glm::dot(across, g));
      ++n;
    }
  return n ? sum / double(n) : 0.0;
}

TEST(SketchPhoto, ToneFollowsTheSourceAndMarksRunAlongItsEdges) {
  for (const char* name : {"coffee.jpg", "chelsea.jpg"}) {
    const Image<float> source = photo(name);
    SketchInput input;
    input.luminance = source;
    const SketchResult sketch = render_sketch(input, SketchParams{}, 7);
    ASSERT_EQ(sketch.picture.width, source.width);
    const double rho = tone_correlation(source, sketch.picture);
    const double along = edge_alignment(source, sketch.picture);
    std::printf("%s: Spearman %.3f, marks along edges %.3f, strokes %zu\n", name, rho, along,
                sketch.counts.strokes);
    EXPECT_GE(rho, 0.8) << name;
    EXPECT_GE(along, 0.65) << name;
    EXPECT_GT(sketch.counts.edge_pixels, 1000u);
    EXPECT_GT(sketch.counts.line_pixels, 100u);
  }
}

}  // namespace
}  // namespace relievo
