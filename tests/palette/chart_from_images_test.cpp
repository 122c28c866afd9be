// Charts from images: a histogram of three flat colours clustered by weighted k-means gives those colours
// back, with their shares; the same seed gives the same chart, whatever the thread count.
#include "palette/chart_from_images.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "core/rng.h"
#include "core/srgb.h"
#include "helpers.h"

namespace relievo {
namespace {

namespace fs = std::filesystem;

const Rgba8 kColors[3] = {{200, 40, 30, 255}, {20, 120, 200, 255}, {240, 220, 90, 255}};

// Three vertical bands: half, a third and a sixth of the width.
Image<Rgba8> three_bands(int width = 120, int height = 40) {
  Image<Rgba8> image(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      image(x, y) = x < width / 2 ? kColors[0] : x < width * 5 / 6 ? kColors[1] : kColors[2];
  return image;
}

Lab lab_of(Rgba8 c) {
  return lab_from_linear(from_srgb8(Rgb8(c)));
}

TEST(ChartFromImages, ThreeFlatColoursAreRecovered) {
  ChartFromImagesParams params;
  params.colors = 3;
  ChartFromImagesReport report;
  const ColorChart chart = chart_from_images({three_bands()}, params, 7, &report);
  ASSERT_EQ(chart.colors.size(), 3u);
  EXPECT_EQ(report.pixels, 120u * 40u);
  EXPECT_EQ(report.occupied_bins, 3u);
  EXPECT_TRUE(report.converged);
  const double shares[3] = {0.5, 1.0 / 3.0, 1.0 / 6.0};
  for (int k = 0; k < 3; ++k) {
    // Heaviest first: the chart's k-th colour is the k-th band.
    EXPECT_LT(delta_e2000(chart.colors[size_t(k)].lab, lab_of(kColors[k])), 2.0f) << k;
    EXPECT_NEAR(chart.colors[size_t(k)].weight, shares[k], 1e-6) << k;
  }
}

TEST(ChartFromImages, NoisyBandsStillGiveTheirColours) {
  Image<Rgba8> image = three_bands(300, 100);
  Rng rng(3);
  for (Rgba8& p : image.pixels)
    for (int c = 0; c < 3; ++c) p[c] = uint8_t(std::clamp(int(p[c]) + int(rng.below(9)) - 4, 0, 255));
  ChartFromImagesParams params;
  params.colors = 3;
  const ColorChart chart = chart_from_images({image}, params, 1);
  ASSERT_EQ(chart.colors.size(), 3u);
  for (int k = 0; k < 3; ++k)
    EXPECT_LT(delta_e2000(chart.colors[size_t(k)].lab, lab_of(kColors[k])), 2.0f) << k;
}

TEST(ChartFromImages, TransparentPixelsAreLeftOut) {
  Image<Rgba8> image = three_bands();
  for (Rgba8& p : image.pixels)
    if (p == kColors[0]) p.a = 0;
  ChartFromImagesParams params;
  params.colors = 3;
  const ColorChart chart = chart_from_images({image}, params, 1);
  EXPECT_EQ(chart.colors.size(), 2u) << "fewer colours than asked when the images hold fewer";
  for (const ChartColor& c : chart.colors) EXPECT_GT(delta_e2000(c.lab, lab_of(kColors[0])), 10.0f);
  Image<Rgba8> clear(4, 4, Rgba8(0));
  EXPECT_THROW(chart_from_images({clear}, params, 1), InputError);
}

Image<Rgba8> gradient_image(uint64_t seed) {
  Image<Rgba8> image(64, 64);
  Rng rng(seed);
  for (Rgba8& p : image.pixels)
    p = Rgba8(uint8_t(rng.below(256)), uint8_t(rng.below(256)), uint8_t(rng.below(256)), 255);
  return image;
}

TEST(ChartFromImages, SameSeedSameChartWhateverTheThreads) {
  const std::vector<Image<Rgba8>> images = {gradient_image(1), gradient_image(2), gradient_image(3)};
  ChartFromImagesParams params;
  params.colors = 6;
  params.threads = 1;
  const ColorChart one = chart_from_images(images, params, 11);
  params.threads = 3;
  const ColorChart three = chart_from_images(images, params, 11);
  ASSERT_EQ(one.colors.size(), 6u);
  ASSERT_EQ(three.colors.size(), one.colors.size());
  for (size_t k = 0; k < one.colors.size(); ++k) {
    EXPECT_EQ(one.colors[k].lab, three.colors[k].lab);
    EXPECT_EQ(one.colors[k].weight, three.colors[k].weight);
  }
  const ColorChart other = chart_from_images(images, params, 12);
  bool differs = false;
  for (size_t k = 0; k < std::min(one.colors.size(), other.colors.size()); ++k)
    differs |= one.colors[k].lab != other.colors[k].lab;
  EXPECT_TRUE(differs) << "another seed starts k-means elsewhere on noise";
}

TEST(ChartFromImages, FilesAndFoldersAreRead) {
  const fs::path dir = test::output_dir("palette_images");
  Image<Rgb8> rgb(three_bands().width, three_bands().height);
  const Image<Rgba8> bands = three_bands();
  for (size_t k = 0; k < rgb.pixels.size(); ++k) rgb.pixels[k] = Rgb8(bands.pixels[k]);
  write_png(dir / "b.png", rgb);
  write_png(dir / "a.PNG", rgb);
  std::ofstream(dir / "notes.txt") << "not an image";
  const std::vector<fs::path> files = image_files({dir});
  ASSERT_EQ(files.size(), 2u);
  EXPECT_EQ(files[0].filename(), "a.PNG");
  ChartFromImagesParams params;
  params.colors = 3;
  ChartFromImagesReport report;
  const ColorChart chart = chart_from_image_files(files, params, 1, &report);
  EXPECT_EQ(report.images, 2u);
  EXPECT_EQ(report.pixels, 2u * 120u * 40u);
  EXPECT_LT(delta_e2000(chart.colors[0].lab, lab_of(kColors[0])), 2.0f);
  EXPECT_NE(chart.source.find("a.PNG"), std::string::npos);

  EXPECT_THROW(image_files({dir / "missing"}), InputError);
  const fs::path empty = test::output_dir("palette_images_empty");
  EXPECT_THROW(image_files({empty}), InputError);
  std::ofstream(dir / "broken.png") << "PNG? no";
  try {
    chart_from_image_files({dir / "a.PNG", dir / "broken.png"}, params, 1);
    FAIL() << "an undecodable image is bad input";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("broken.png"), std::string::npos) << e.what();
  }
}

TEST(WeightedKmeans, RejectsBadInput) {
  EXPECT_THROW(weighted_kmeans({Lab(1.0f)}, {1.0, 2.0}, {}, 1), InputError);
  EXPECT_THROW(weighted_kmeans({Lab(1.0f)}, {0.0}, {}, 1), InputError);
  EXPECT_THROW(weighted_kmeans({Lab(1.0f)}, {1.0}, {0, 10}, 1), InputError);
  const KmeansResult one = weighted_kmeans({Lab(10.0f), Lab(20.0f)}, {1.0, 3.0}, {1, 10}, 1);
  ASSERT_EQ(one.centers.size(), 1u);
  EXPECT_NEAR(one.centers[0].x, 17.5f, 1e-4f) << "the weighted mean";
}

}  // namespace
}  // namespace relievo
