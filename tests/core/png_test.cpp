#include "core/png.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/error.h"
#include "core/rng.h"
#include "helpers.h"

namespace relievo {

TEST(Png, SixteenBitRoundTripIsExact) {
  const auto dir = test::output_dir("png16");
  Image<uint16_t> image(37, 19);
  Rng rng(1);
  for (auto& v : image.pixels) v = uint16_t(rng.next());
  write_png16(dir / "h.png", image);
  const Image<uint16_t> back = read_png16(dir / "h.png");
  ASSERT_EQ(back.width, 37);
  ASSERT_EQ(back.height, 19);
  EXPECT_EQ(back.pixels, image.pixels);
}

TEST(Png, RgbRoundTripIsExact) {
  const auto dir = test::output_dir("png8");
  Image<Rgb8> image(5, 4);
  for (int i = 0; i < 20; ++i) image.pixels[size_t(i)] = Rgb8(uint8_t(i * 12), uint8_t(255 - i), uint8_t(i));
  write_png(dir / "c.png", image);
  const Image<Rgba8> back = read_png_rgba(dir / "c.png");
  ASSERT_EQ(back.pixels.size(), image.pixels.size());
  for (size_t i = 0; i < image.pixels.size(); ++i) {
    EXPECT_EQ(Rgb8(back.pixels[i]), image.pixels[i]);
    EXPECT_EQ(back.pixels[i].a, 255);
  }
}

TEST(Png, GarbledFileIsAnInputError) {
  const auto dir = test::output_dir("png_bad");
  { std::FILE* f = std::fopen((dir / "bad.png").c_str(), "wb"); std::fputs("not a png", f); std::fclose(f); }
  EXPECT_THROW(read_png_rgba(dir / "bad.png"), InputError);
  EXPECT_THROW(read_png16(dir / "missing.png"), InputError);
}

TEST(Png, UnormConversionClampsAndRounds) {
  EXPECT_EQ(to_unorm8(-1.0f), 0);
  EXPECT_EQ(to_unorm8(2.0f), 255);
  EXPECT_EQ(to_unorm8(0.5f), 128);
  EXPECT_EQ(to_unorm8(std::numeric_limits<float>::quiet_NaN()), 0);
}

}  // namespace relievo
