// `relievo animate` itself: the files of an orbit, the seeds-once / frame-as-a-job path a batch manifest
// uses (the same bytes as the whole orbit's frame), and its one-line errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "core/file_io.h"
#include "core/report.h"
#include "run_program.h"

namespace relievo {
namespace {

namespace fs = std::filesystem;
using test::run_program_line;
using test::shell_quoted;

const std::string kModel = std::string(RELIEVO_SOURCE_DIR) + "/models/spot.ply";

fs::path fresh(const std::string& name) {
  const fs::path dir = fs::path(RELIEVO_TEST_OUTPUT_DIR) / "animate_cli" / name;
  fs::remove_all(dir);
  return dir;
}

test::ProgramRun animate(const std::string& arguments) {
  return run_program_line(RELIEVO_EXE, "animate " + shell_quoted(kModel) + " --quiet " + arguments);
}

TEST(AnimateCli, WritesFramesAndAFrameJobMatchesTheOrbit) {
  const fs::path orbit = fresh("orbit"), seeds = fresh("seeds"), one = fresh("one");
  const std::string common = " --orbit 10:16 --frames 4 --size 96 --style clay";
  ASSERT_EQ(animate("-o " + shell_quoted(orbit.string()) + common).code, 0);
  const nlohmann::json frames = read_json(orbit / "frames.json");
  ASSERT_EQ(frames["frames"].size(), 4u);
  for (int k = 0; k < 4; ++k) {
    const nlohmann::json& f = frames["frames"][size_t(k)];
    EXPECT_TRUE(fs::exists(orbit / f["file"].get<std::string>()));
    EXPECT_GT(f["counts"]["strokes"].get<int>(), 50);
    EXPECT_NEAR(f["yaw"].get<double>(), 10.0 + 2.0 * k, 1e-4);
  }
  EXPECT_EQ(read_json(orbit / "report.json")["model"], kModel);

  ASSERT_EQ(animate("-o " + shell_quoted(seeds.string()) + common + " --seeds-only").code, 0);
  ASSERT_TRUE(fs::exists(seeds / "seeds.json"));
  EXPECT_FALSE(fs::exists(seeds / "frame_0000.png"));
  ASSERT_EQ(animate("-o " + shell_quoted(one.string()) + common + " --frame 2 --seeds " +
                    shell_quoted((seeds / "seeds.json").string()))
                .code,
            0);
  EXPECT_FALSE(fs::exists(one / "frame_0001.png"));
  EXPECT_EQ(read_file(one / "frame_0002.png"), read_file(orbit / "frame_0002.png"));
}

TEST(AnimateCli, RejectsBadInputWithOneLine) {
  const fs::path out = fresh("bad");
  const test::ProgramRun orbit = animate("-o " + shell_quoted(out.string()) + " --orbit 10 --frames 3");
  EXPECT_EQ(orbit.code, 1);
  EXPECT_NE(orbit.err.find("--orbit"), std::string::npos) << orbit.err;
  const test::ProgramRun frame = animate("-o " + shell_quoted(out.string()) + " --frames 3 --frame 3");
  EXPECT_EQ(frame.code, 1);
  EXPECT_FALSE(fs::exists(out));
  // --video without ffmpeg on PATH fails up front, before any frame is rendered.
  const test::ProgramRun video = run_program_line(
      "env", "PATH=/nonexistent " + shell_quoted(RELIEVO_EXE) + " animate " + shell_quoted(kModel) +
                 " --quiet --frames 2 --size 64 --video -o " + shell_quoted(out.string()));
  EXPECT_EQ(video.code, 1);
  EXPECT_NE(video.err.find("ffmpeg"), std::string::npos) << video.err;
  EXPECT_EQ(std::count(video.err.begin(), video.err.end(), '\n'), 1);
  EXPECT_FALSE(fs::exists(out));
}

TEST(AnimateCli, EncodesAVideoWithFfmpeg) {
  if (std::system("command -v ffmpeg > /dev/null 2>&1") != 0) GTEST_SKIP() << "ffmpeg is not installed";
  const fs::path out = fresh("video");
  ASSERT_EQ(animate("-o " + shell_quoted(out.string()) + " --frames 3 --size 64 --video").code, 0);
  EXPECT_GT(fs::file_size(out / "animation.mp4"), 100u);
  EXPECT_TRUE(fs::exists(out / "frame_0002.png"));
}

}  // namespace
}  // namespace relievo
