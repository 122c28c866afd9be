// The `relievo generate` and `relievo styles` command lines: exit codes, one-line errors, quiet runs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>

#include "core/file_io.h"
#include "core/report.h"
#include "helpers.h"
#include "run_program.h"

namespace relievo {
namespace {

namespace fs = std::filesystem;

// Runs `relievo <args>` (a word list as written), capturing both streams.
test::ProgramRun relievo(const std::string& args) {
  return test::run_program_line(RELIEVO_EXE, args);
}

size_t lines(const std::string& text) {
  return size_t(std::count(text.begin(), text.end(), '\n'));
}

fs::path write_model(const fs::path& dir) {
  const Mesh sphere = test::make_sphere(1.0f, 16, 32, true);
  std::ostringstream obj;
  for (size_t i = 0; i < sphere.positions.size(); ++i) {
    const glm::vec3 p = sphere.positions[i];
    obj << "v " << p.x << ' ' << p.y << ' ' << p.z << ' ' << sphere.colors[i].r << " 0.5 0.5\n";
  }
  for (const glm::uvec3& t : sphere.triangles)
    obj << "f " << t.x + 1 << ' ' << t.y + 1 << ' ' << t.z + 1 << '\n';
  write_file_atomic(dir / "model.obj", obj.str());
  return dir / "model.obj";
}

TEST(GenerateCli, QuietRunWritesTheFolderAndNothingElse) {
  const fs::path dir = test::output_dir("cli_generate");
  const fs::path model = write_model(dir);
  const test::ProgramRun run = relievo("generate '" + model.string() + "' -o '" + (dir / "out").string() +
                                       "' --size 96 --style bronze --seed 5 --light -0.5,0.25,0.8 --quiet");
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_EQ(run.out, "");
  EXPECT_EQ(run.err, "");
  const nlohmann::json report = read_json(dir / "out" / "report.json");
  EXPECT_EQ(report["style"], "bronze");
  EXPECT_EQ(report["seed"], 5);
  EXPECT_EQ(report["parameters"]["canvas"]["size"], 96);
  EXPECT_NEAR(report["parameters"]["preview"]["light"][0].get<float>(), -0.5f, 1e-6f);
  EXPECT_NEAR(report["preview"]["light_position"][0].get<float>(), 0.0f, 1e-6f);  // 0.5 + (−0.5)
}

TEST(GenerateCli, AnnouncesEveryFileUnlessQuiet) {
  const fs::path dir = test::output_dir("cli_generate_loud");
  const test::ProgramRun run =
      relievo("generate '" + write_model(dir).string() + "' -o '" + (dir / "out").string() + "' --size 64");
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_NE(run.out.find("wrote " + (dir / "out" / "relief.glb").string()), std::string::npos);
  EXPECT_NE(run.out.find("report.json"), std::string::npos);
}

TEST(GenerateCli, ModelWithoutColoursIsWarnedAboutButRuns) {
  const fs::path dir = test::output_dir("cli_generate_plain");
  const Mesh sphere = test::make_sphere(1.0f, 12, 24, true);
  std::ostringstream obj;
  for (const glm::vec3& p : sphere.positions) obj << "v " << p.x << ' ' << p.y << ' ' << p.z << '\n';
  for (const glm::uvec3& t : sphere.triangles)
    obj << "f " << t.x + 1 << ' ' << t.y + 1 << ' ' << t.z + 1 << '\n';
  write_file_atomic(dir / "plain.obj", obj.str());
  const std::string command =
      "generate '" + (dir / "plain.obj").string() + "' -o '" + (dir / "out").string() + "' --size 64";
  const test::ProgramRun run = relievo(command);
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_NE(run.err.find("warning: " + (dir / "plain.obj").string() + ": no vertex colours"),
            std::string::npos)
      << run.err;
  EXPECT_FALSE(read_json(dir / "out" / "report.json")["load"]["had_colors"].get<bool>());
  const test::ProgramRun quiet = relievo(command + " --quiet");
  ASSERT_EQ(quiet.code, 0) << quiet.err;
  EXPECT_EQ(quiet.err, "");
}

TEST(GenerateCli, BadInputExitsTwoWithOneLine) {
  const fs::path dir = test::output_dir("cli_generate_bad");
  const fs::path out = dir / "out";
  test::ProgramRun run =
      relievo("generate '" + (dir / "missing.obj").string() + "' -o '" + out.string() + "'");
  EXPECT_EQ(run.code, 2);
  EXPECT_EQ(lines(run.err), 1u);
  EXPECT_EQ(run.err.rfind("relievo: error: ", 0), 0u);
  EXPECT_FALSE(fs::exists(out));

  const fs::path model = write_model(dir);
  write_file_atomic(dir / "broken.json", std::string("{\"canvas\": {"));
  run = relievo("generate '" + model.string() + "' -o '" + out.string() + "' --config '" +
                (dir / "broken.json").string() + "'");
  EXPECT_EQ(run.code, 2);
  EXPECT_EQ(lines(run.err), 1u);
  EXPECT_FALSE(fs::exists(out));

  write_file_atomic(dir / "unknown.json", std::string("{\"relief\": {\"hieght_ratio\": 2}}"));
  run = relievo("generate '" + model.string() + "' -o '" + out.string() + "' --config '" +
                (dir / "unknown.json").string() + "'");
  EXPECT_EQ(run.code, 2);
  EXPECT_EQ(lines(run.err), 1u);
  EXPECT_NE(run.err.find("relief.hieght_ratio: unknown parameter"), std::string::npos);
  EXPECT_FALSE(fs::exists(out));
}

TEST(GenerateCli, UsageErrorsExitOne) {
  const fs::path dir = test::output_dir("cli_generate_usage");
  const std::string model = write_model(dir).string();
  const std::vector<std::string> usages = {
      "generate '" + model + "' --style wood", "generate '" + model + "' --width-mm 80",
      "generate '" + model + "' --light 1,2", "generate", "generate '" + model + "' --size 0"};
  for (const std::string& args : usages) {
    const test::ProgramRun run = relievo(args);
    EXPECT_EQ(run.code, 1) << args;
    EXPECT_EQ(lines(run.err), 1u) << args << ": " << run.err;
  }
}

TEST(StylesCli, PrintsTheFourPresetsAsJson) {
  const fs::path dir = test::output_dir("cli_styles");
  test::ProgramRun run = relievo("styles");
  ASSERT_EQ(run.code, 0);
  const nlohmann::json presets = nlohmann::json::parse(run.out);
  for (const char* style : {"oil", "clay", "bronze", "stone"}) EXPECT_TRUE(presets.contains(style)) << style;
  run = relievo("styles --style clay");
  ASSERT_EQ(run.code, 0);
  const nlohmann::json clay = nlohmann::json::parse(run.out);
  EXPECT_EQ(clay["style"], "clay");
  // A printed preset is a valid config.
  write_file_atomic(dir / "clay.json", run.out);
  const test::ProgramRun generate =
      relievo("generate '" + write_model(dir).string() + "' -o '" + (dir / "out").string() +
              "' --size 64 --quiet --config '" + (dir / "clay.json").string() + "'");
  EXPECT_EQ(generate.code, 0) << generate.err;
  EXPECT_EQ(read_json(dir / "out" / "report.json")["style"], "clay");
}

}  // namespace
}  // namespace relievo
