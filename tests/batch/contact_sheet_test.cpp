#include "batch/contact_sheet.h"

#include <gtest/gtest.h>

#include "helpers.h"

namespace relievo {
namespace {

TEST(ContactSheet, ThumbnailsAverageAreasAndKeepTheAspect) {
  Image<Rgba8> checker(400, 200, Rgba8(0, 0, 0, 255));
  for (int y = 0; y < 200; ++y)
    for (int x = 0; x < 400; ++x)
      if ((x + y) % 2) checker(x, y) = Rgba8(255, 255, 255, 255);
  const Image<Rgb8> t = thumbnail(checker, 100, Rgb8(0, 0, 0));
  ASSERT_EQ(t.width, 100);
  ASSERT_EQ(t.height, 50);
  for (const Rgb8 p : t.pixels) EXPECT_NEAR(int(p.r), 128, 1);
  // Transparent pixels show the paper; a small image is not enlarged.
  const Image<Rgb8> clear = thumbnail(Image<Rgba8>(10, 20, Rgba8(255, 0, 0, 0)), 100, Rgb8(1, 2, 3));
  EXPECT_EQ(clear.width, 10);
  EXPECT_EQ(clear(5, 5), Rgb8(1, 2, 3));
}

TEST(ContactSheet, ACellPerPictureInOrderAndMissingOnesMarked) {
  const std::filesystem::path dir = test::output_dir("contact_sheet");
  write_png(dir / "red.png", Image<Rgb8>(50, 50, Rgb8(255, 0, 0)));
  write_png(dir / "blue.png", Image<Rgb8>(300, 150, Rgb8(0, 0, 255)));
  ContactSheetParams params;
  params.tile = 40;
  params.gap = 2;
  const Image<Rgb8> sheet = contact_sheet({dir / "red.png", dir / "blue.png", {}, dir / "none.png", dir / "red.png"}, params);
  // Five cells: three columns, two rows.
  EXPECT_EQ(sheet.width, 3 * 42 + 2);
  EXPECT_EQ(sheet.height, 2 * 42 + 2);
  EXPECT_EQ(sheet(2 + 20, 2 + 20), Rgb8(255, 0, 0));
  EXPECT_EQ(sheet(44 + 20, 2 + 20), Rgb8(0, 0, 255));
  EXPECT_EQ(sheet(44 + 20, 2 + 2), params.paper) << "the wide picture is letterboxed";
  EXPECT_EQ(sheet(86 + 20, 2 + 20), params.missing);
  EXPECT_EQ(sheet(2 + 20, 44 + 20), params.missing) << "an unreadable file";
  EXPECT_EQ(sheet(44 + 20, 44 + 20), Rgb8(255, 0, 0));
  EXPECT_EQ(sheet(0, 0), params.paper);
}

}  // namespace
}  // namespace relievo
