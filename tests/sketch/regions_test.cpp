// Regions files (read_regions) — every fault refused with one line naming the file — and their labels.
#include "sketch/regions.h"

#include <gtest/gtest.h>

#include <fstream>

#include "core/error.h"
#include "helpers.h"

namespace relievo {
namespace {

std::filesystem::path write_text(const std::filesystem::path& dir, const std::string& name,
                                 const std::string& text) {
  const std::filesystem::path path = dir / name;
  std::ofstream(path) << text;
  return path;
}

// A one-region file whose region object holds `fields` beside a valid polygon unless fields has one.
std::string one_region(const std::string& fields) {
  const std::string polygon = R"("polygon": [[10, 10], [90, 10], [90, 60], [10, 60]])";
  if (fields.find("\"polygon\"") != std::string::npos) return R"({"regions": [{)" + fields + "}]}";
  return R"({"regions": [{)" + polygon + (fields.empty() ? "" : ", " + fields) + "}]}";
}

TEST(ReadRegions, ReadsFieldsAndDefaults) {
  const auto dir = test::output_dir("sketch_regions_valid");
  const auto path = write_text(dir, "regions.json", R"({"regions": [
      {"name": "hair", "polygon": [[0, 0], [100, 0], [50, 40]], "pencil": "5B", "cell_size": 36,
       "density": 2.5, "k1": 0, "k2": 100},
      {"polygon": [[10, 10], [20, 10], [20, 20], [10, 20]]}]})");
  const std::vector<SketchRegion> regions = read_regions(path, 100, 80);
  ASSERT_EQ(regions.size(), 2u);
  EXPECT_EQ(regions[0].name, "hair");
  EXPECT_EQ(regions[0].polygon.size(), 3u);
  EXPECT_EQ(regions[0].polygon[2], glm::vec2(50, 40));
  EXPECT_EQ(regions[0].pencil, "5B");
  EXPECT_EQ(regions[0].cell_size, 36.0f);
  EXPECT_EQ(regions[0].density, 2.5f);
  EXPECT_EQ(regions[0].k1, 0.0f);
  EXPECT_EQ(regions[0].k2, 100.0f);
  const SketchRegion defaults;
  EXPECT_EQ(regions[1].name, "region-1");
  EXPECT_EQ(regions[1].pencil, defaults.pencil);
  EXPECT_EQ(regions[1].cell_size, defaults.cell_size);
  EXPECT_EQ(regions[1].density, defaults.density);
}

TEST(ReadRegions, PencilGradesRunFromHardToSoft) {
  EXPECT_EQ(pencil_grade("9H"), 0);
  EXPECT_EQ(pencil_grade("H"), 8);
  EXPECT_EQ(pencil_grade("F"), 9);
  EXPECT_EQ(pencil_grade("HB"), 10);
  EXPECT_EQ(pencil_grade("B"), 11);
  EXPECT_EQ(pencil_grade("8B"), 18);
  for (const char* bad : {"", "9B", "10H", "1B", "hb", "B ", "HH"}) EXPECT_FALSE(pencil_grade(bad)) << bad;
}

struct BadCase {
  const char* what;
  std::string text;
  const char* fault;  // a word the message must hold
};

TEST(ReadRegions, EveryFaultIsOneLineNamingTheFile) {
  const std::vector<BadCase> cases = {
      {"malformed", R"({"regions": [)", "JSON"},
      {"not an object", R"([1, 2])", "regions"},
      {"regions not a list", R"({"regions": 3})", "regions"},
      {"region not an object", R"({"regions": [7]})", "object"},
      {"no polygon", R"({"regions": [{"name": "a"}]})", "polygon"},
      {"polygon not a list", one_region(R"("polygon": 5)"), "polygon"},
      {"two points", one_region(R"("polygon": [[0, 0], [5, 5]])"), "at least 3"},
      {"point not a pair", one_region(R"("polygon": [[0, 0], [5, 5], [1, 2, 3]])"), "[x, y]"},
      {"point not numbers", one_region(R"("polygon": [[0, 0], [5, 5], ["1", 2]])"), "[x, y]"},
      {"non-finite point", one_region(R"("polygon": [[0, 0], [5, 5], [1e39, 2]])"), "finite"},
      {"outside the image", one_region(R"("polygon": [[200, 0], [300, 0], [300, 50]])"), "covers no pixel"},
      {"outside, negative", one_region(R"("polygon": [[-50, -50], [-1, -50], [-1, -1]])"), "covers no pixel"},
      {"unknown pencil", one_region(R"("pencil": "10B")"), "pencil"},
      {"pencil not a string", one_region(R"("pencil": 2)"), "pencil"},
      {"cell size small", one_region(R"("cell_size": 14.9)"), "cell_size"},
      {"cell size large", one_region(R"("cell_size": 37)"), "cell_size"},
      {"cell size a string", one_region(R"("cell_size": "20")"), "not a number"},
      {"density negative", one_region(R"("density": -0.1)"), "density"},
      {"density large", one_region(R"("density": 11)"), "density"},
      {"k1 large", one_region(R"("k1": 100.5)"), "k1"},
      {"k2 negative", one_region(R"("k2": -1)"), "k2"},
      {"k2 null", one_region(R"("k2": null)"), "k2"},
      {"name not a string", one_region(R"("name": 3)"), "name"},
      {"empty name", one_region(R"("name": "")"), "name"},
      {"duplicate names",
       R"({"regions": [{"name": "eye", "polygon": [[0, 0], [9, 0], [9, 9]]},
                       {"name": "eye", "polygon": [[0, 0], [9, 0], [0, 9]]}]})",
       "eye"},
      {"default name taken",
       R"({"regions": [{"name": "region-1", "polygon": [[0, 0], [9, 0], [9, 9]]},
                       {"polygon": [[0, 0], [9, 0], [0, 9]]}]})",
       "region-1"},
  };
  const auto dir = test::output_dir("sketch_regions_bad");
  for (size_t i = 0; i < cases.size(); ++i) {
    const auto path = write_text(dir, "bad-" + std::to_string(i) + ".json", cases[i].text);
    try {
      read_regions(path, 100, 80);
      ADD_FAILURE() << cases[i].what << ": accepted";
    } catch (const InputError& e) {
      const std::string message = e.what();
      EXPECT_EQ(message.rfind(path.string() + ": ", 0), 0u) << cases[i].what << ": " << message;
      EXPECT_EQ(message.find('\n'), std::string::npos) << cases[i].what << ": " << message;
      EXPECT_NE(message.find(cases[i].fault), std::string::npos) << cases[i].what << ": " << message;
    }
  }
}

TEST(ReadRegions, MissingFileIsInputError) {
  const auto path = test::output_dir("sketch_regions_missing") / "none.json";
  try {
    read_regions(path, 100, 80);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
}

TEST(ReadRegions, PolygonPartlyOutsideIsKept) {
  const auto dir = test::output_dir("sketch_regions_partly");
  const auto path =
      write_text(dir, "r.json", one_region(R"("polygon": [[-50, -50], [10, -50], [10, 10], [-50, 10]])"));
  const auto regions = read_regions(path, 100, 80);
  const Image<int32_t> labels = region_labels(regions, 100, 80);
  EXPECT_EQ(labels(0, 0), 0);
  EXPECT_EQ(labels(9, 9), 0);
  EXPECT_EQ(labels(10, 10), -1);
}

SketchRegion square(float x0, float y0, float x1, float y1) {
  SketchRegion r;
  r.polygon = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  return r;
}

TEST(RegionLabels, PixelCentresDecide) {
  const Image<int32_t> labels = region_labels({square(2, 2, 5, 5)}, 8, 8);
  int covered = 0;
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) {
      const bool inside = x >= 2 && x < 5 && y >= 2 && y < 5;
      EXPECT_EQ(labels(x, y), inside ? 0 : -1) << x << "," << y;
      covered += labels(x, y) == 0;
    }
  EXPECT_EQ(covered, 9);
  // A square between pixel centres covers none.
  EXPECT_EQ(region_labels({square(2.6f, 2.6f, 3.4f, 3.4f)}, 8, 8)(3, 3), -1);
}

TEST(RegionLabels, LastListedWins) {
  const std::vector<SketchRegion> regions = {square(0, 0, 20, 20), square(10, 10, 30, 30),
                                             square(5, 5, 15, 15)};
  const Image<int32_t> labels = region_labels(regions, 32, 32);
  EXPECT_EQ(labels(2, 2), 0);
  EXPECT_EQ(labels(18, 18), 1);  // 0 and 1 overlap: 1 wins
  EXPECT_EQ(labels(12, 12), 2);  // all three: the last
  EXPECT_EQ(labels(7, 7), 2);
  EXPECT_EQ(labels(25, 25), 1);
  EXPECT_EQ(labels(31, 0), -1);
}

TEST(RegionLabels, EvenOddLeavesHoles) {
  // A frame traced as one polygon: outer square, a cut to the inner square, the inner one, back out.
  SketchRegion frame;
  frame.polygon = {{0, 0},   {30, 0},  {30, 30}, {0, 30},  {0, 10},
                   {10, 10}, {10, 20}, {20, 20}, {20, 10}, {0, 10}};
  // And a pentagram: its middle pentagon is crossed twice, so even-odd leaves it out.
  SketchRegion star;
  for (int i = 0; i < 5; ++i) {
    const float a = float(i) * 4.0f * std::numbers::pi_v<float> / 5.0f - std::numbers::pi_v<float> / 2.0f;
    star.polygon.push_back(glm::vec2(70, 50) + 20.0f * glm::vec2(std::cos(a), std::sin(a)));
  }
  const Image<int32_t> labels = region_labels({frame, star}, 100, 80);
  EXPECT_EQ(labels(5, 5), 0);
  EXPECT_EQ(labels(15, 15), -1);  // the frame's hole
  EXPECT_EQ(labels(25, 25), 0);
  EXPECT_EQ(labels(70, 50), -1);  // the star's middle
  EXPECT_EQ(labels(70, 33), 1);   // its top point
}

}  // namespace
}  // namespace relievo
