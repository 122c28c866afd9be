#include "view/scene.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <thread>

#include "compose/bake.h"
#include "compose/srgb.h"
#include "compose/stroke_domes.h"
#include "core/error.h"
#include "core/png.h"
#include "core/report.h"
#include "helpers.h"
#include "view/regenerate_worker.h"

namespace relievo::view {
namespace {

ReliefMaps dome_maps(int width = 64, int height = 48) {
  const std::vector<StrokeMesh> meshes = {
      test::make_dome({0.5f, 0.35f}, 0.2f, 0.05f, {0.7f, 0.3f, 0.2f}, 16, 48)};
  return bake(compose(meshes, {width, height}));
}

std::filesystem::path write_folder(const std::string& name, const ReliefMaps& maps) {
  const auto dir = test::output_dir(name);
  write_relief_maps(maps, dir);
  write_json(dir / "report.json", {{"maps", {{"height_scale", maps.height_scale}}}, {"style", "clay"}});
  return dir;
}

TEST(DecodeReliefMaps, InvertsTheBake) {
  const ReliefMaps maps = dome_maps();
  const auto dir = write_folder("scene_decode", maps);
  const Scene scene = load_scene(dir);
  ASSERT_TRUE(scene.has_relief());
  const ReliefImages& r = scene.relief;
  ASSERT_EQ(r.height.width, 64);
  ASSERT_EQ(r.height.height, 48);
  EXPECT_EQ(scene.extent(), glm::vec2(1.0f, 48.0f / 64.0f));
  EXPECT_EQ(scene.style, "clay");
  float top = 0.0f;
  for (int j = 0; j < 48; ++j)
    for (int i = 0; i < 64; ++i) {
      EXPECT_NEAR(r.height(i, j), maps.height_at(i, j), 1e-6f);
      EXPECT_EQ(Rgb8(r.normal(i, j)), maps.normal(i, j)) << "normals keep the bake's encoding";
      EXPECT_EQ(Rgb8(r.albedo(i, j)), maps.albedo(i, j));
      top = std::max(top, r.height(i, j));
    }
  EXPECT_NEAR(top, maps.height_scale, 1e-6f);
  // The dome's left flank leans toward -x, in relief space as in the map.
  const int cx = 32, cy = 48 - int(0.35f * 64.0f);
  const auto normal = [&](int i, int j) {
    return glm::vec3(glm::vec3(r.normal(i, j))) / 255.0f * 2.0f - 1.0f;
  };
  EXPECT_LT(normal(cx - 8, cy).x, -0.05f);
  EXPECT_GT(normal(cx + 8, cy).x, 0.05f);
  // The albedo is the stroke colour, sRGB-encoded.
  EXPECT_NEAR(from_srgb8(Rgb8(r.albedo(cx, cy))).r, 0.7f, 0.02f);
}

TEST(LoadScene, RejectsIncompleteFolders) {
  const ReliefMaps maps = dome_maps(16, 16);
  const auto dir = write_folder("scene_incomplete", maps);
  std::filesystem::remove(dir / "normal.png");
  try {
    load_scene(dir);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("normal.png"), std::string::npos);
  }
  const auto no_scale = write_folder("scene_no_scale", maps);
  write_json(no_scale / "report.json", {{"maps", {{"width", 16}}}});
  EXPECT_THROW(load_scene(no_scale), InputError);
  EXPECT_THROW(load_scene(no_scale / "nothing-here.obj"), InputError);
}

// A lineart folder of 40 × 30 pixels whose report names a model that is gone: one region, the square
// [5, 25]², and a drawing with a black dot.
std::filesystem::path write_lineart_folder(const std::string& name) {
  const auto dir = test::output_dir(name);
  Image<uint8_t> drawing(40, 30, 255);
  drawing(10, 10) = 0;
  write_png(dir / "lineart.png", drawing);
  write_json(
      dir / "segments.json",
      {{"width", 40},
       {"height", 30},
       {"regions", {{{"boundary", {{5, 5}, {25, 5}, {25, 25}, {5, 25}}}, {"backbone_seed", {15, 15}}}}}});
  write_json(dir / "report.json",
             {{"model", "gone.obj"},
              {"parameters", {{"size", 40}, {"spacing", 0.01}, {"c_min", 0.2}, {"seed", 3}}}});
  return dir;
}

TEST(LoadScene, ReadsALineartFolder) {
  const auto dir = write_lineart_folder("scene_lineart");
  const Scene scene = load_scene(dir);
  ASSERT_TRUE(scene.lineart);
  EXPECT_FALSE(scene.has_model()) << "the report's model is gone";
  EXPECT_FALSE(scene.has_relief());
  const LineartScene& art = *scene.lineart;
  EXPECT_EQ(art.size(), glm::ivec2(40, 30));
  EXPECT_EQ(art.drawing(10, 10), 0.0f);
  EXPECT_EQ(art.drawing(11, 10), 1.0f);
  EXPECT_TRUE(art.lic.empty()) << "no lic.png";
  ASSERT_EQ(art.segmentation.regions.size(), 1u);
  EXPECT_EQ(art.segmentation.regions[0].area, 400u) << "without the model every pixel counts as covered";
  EXPECT_EQ(art.settings.pipeline.canvas.width, 40);
  EXPECT_EQ(art.settings.pipeline.seed, 3u);
  EXPECT_FLOAT_EQ(art.settings.params.spacing, 0.01f);
  EXPECT_FLOAT_EQ(art.settings.params.c_min, 0.2f);
  EXPECT_EQ(art.folder, dir);
}

TEST(LoadScene, RefusesBrokenLineartFolders) {
  const auto expect_refused = [](const std::filesystem::path& dir, const std::string& naming) {
    try {
      load_scene(dir);
      ADD_FAILURE() << dir << ": no error";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(naming), std::string::npos) << e.what();
    }
  };
  const auto missing = write_lineart_folder("scene_lineart_missing");
  std::filesystem::remove(missing / "segments.json");
  expect_refused(missing, "segments.json");
  const auto size = write_lineart_folder("scene_lineart_size");
  write_json(size / "segments.json", {{"width", 41}, {"height", 30}, {"regions", nlohmann::json::array()}});
  expect_refused(size, "differ in size");
  const auto range = write_lineart_folder("scene_lineart_range");
  write_json(range / "report.json", {{"parameters", {{"spacing", 0.5}, {"c_min", 0.3}}}});
  expect_refused(range, "spacing");
  const auto type = write_lineart_folder("scene_lineart_type");
  write_json(type / "report.json", {{"parameters", {{"spacing", "wide"}, {"c_min", 0.3}}}});
  expect_refused(type, "spacing");
}

TEST(RegenerateWorker, RunsJobsOffTheCallingThreadAndReportsErrors) {
  RegenerateWorker worker;
  const std::thread::id caller = std::this_thread::get_id();
  std::thread::id ran_on;
  worker.request([&](JobProgress& p) {
    ran_on = std::this_thread::get_id();
    p.stage("canvas", 0.5f);
    Scene s;
    s.style = "oil";
    return s;
  });
  RegenerateResult result;
  for (int i = 0; i < 2000 && !worker.take_result(&result); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  ASSERT_TRUE(result.succeeded) << result.error;
  EXPECT_EQ(result.scene.style, "oil");
  EXPECT_NE(ran_on, caller);
  EXPECT_FALSE(worker.take_result(&result)) << "a result is taken once";

  worker.request([](JobProgress&) -> Scene { throw InputError("model.obj", "covers no pixel"); });
  RegenerateResult failure;
  for (int i = 0; i < 2000 && !worker.take_result(&failure); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  EXPECT_FALSE(failure.succeeded);
  EXPECT_EQ(failure.error, "model.obj: covers no pixel");
}

TEST(RegenerateWorker, TheLatestQueuedRequestWins) {
  RegenerateWorker worker;
  std::atomic<bool> release{false}, started{false};
  worker.request([&](JobProgress&) {
    started = true;
    while (!release) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    Scene s;
    s.style = "first";
    return s;
  });
  while (!started) std::this_thread::yield();
  for (const char* style : {"second", "third"})
    worker.request([style](JobProgress&) {
      Scene s;
      s.style = style;
      return s;
    });
  EXPECT_TRUE(worker.busy());
  release = true;
  std::vector<std::string> seen;
  RegenerateResult result;
  for (int i = 0; i < 4000 && worker.busy(); ++i) {
    if (worker.take_result(&result)) seen.push_back(result.scene.style);
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  if (worker.take_result(&result)) seen.push_back(result.scene.style);
  ASSERT_FALSE(seen.empty());
  EXPECT_EQ(seen.back(), "third");
  EXPECT_EQ(std::count(seen.begin(), seen.end(), std::string("second")), 0) << "replaced before it started";
}

}  // namespace
}  // namespace relievo::view
