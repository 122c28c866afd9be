// The `relievo generate` and `relievo styles` command lines: exit codes, one-line errors, quiet runs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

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
  const std::string out = " -o '" + (dir / "out").string() + "'";
  const std::vector<std::string> usages = {"generate '" + model + "' --style wood",
                                           "generate '" + model + "' --width-mm 80",
                                           "generate '" + model + "' --light 1,2",
                                           "generate",
                                           "generate '" + model + "' --size 0",
                                           "generate '" + model + "' --light nan,0,0" + out,
                                           "generate '" + model + "' --light 0,inf,0" + out,
                                           "generate '" + model + "' --light 0,0,1e9" + out,
                                           "generate '" + model + "' --turntable -1" + out,
                                           "generate '" + model + "' --base-color 0,2,0" + out,
                                           "generate '" + model + "' --yaw nan" + out,
                                           "generate '" + model + "' --form flat" + out,
                                           "generate '" + model + "' --form-depth 0.7" + out,
                                           "generate '" + model + "' --form-compression -1" + out};
  for (const std::string& args : usages) {
    const test::ProgramRun run = relievo(args);
    EXPECT_EQ(run.code, 1) << args;
    EXPECT_EQ(lines(run.err), 1u) << args << ": " << run.err;
  }
  EXPECT_FALSE(fs::exists(dir / "out"));
  const test::ProgramRun light = relievo("generate '" + model + "' --light nan,0,0" + out);
  EXPECT_NE(light.err.find("--light"), std::string::npos) << light.err;
  EXPECT_NE(light.err.find("[-100, 100]"), std::string::npos) << light.err;
}

// Every command takes the camera and output options from one shared group: the same ranges, the same
// exit code.
TEST(GenerateCli, EveryCommandRejectsTheSameBadCameraAndAnEmptyOutput) {
  const fs::path dir = test::output_dir("cli_shared_options");
  const std::string model = write_model(dir).string();
  const fs::path before = fs::current_path();
  for (const char* command : {"generate", "canvas", "strokes", "meshes"}) {
    const std::string head = std::string(command) + " '" + model + "'";
    for (const std::string& bad : {std::string(" --pitch 90"), std::string(" --pitch -90"),
                                   std::string(" --yaw inf"), std::string(" --size 8193")}) {
      const test::ProgramRun run = relievo(head + " -o '" + (dir / "out").string() + "'" + bad);
      EXPECT_EQ(run.code, 1) << command << bad;
      EXPECT_EQ(lines(run.err), 1u) << command << bad << ": " << run.err;
      EXPECT_NE(run.err.find(bad.substr(1, bad.find(' ', 1) - 1)), std::string::npos) << run.err;
    }
    const test::ProgramRun empty = relievo(head + " -o '' --size 64");
    EXPECT_EQ(empty.code, 1) << command << ": " << empty.err;
    EXPECT_NE(empty.err.find("--output"), std::string::npos) << empty.err;
  }
  EXPECT_FALSE(fs::exists(dir / "out"));
  for (const char* product : {"report.json", "preview.png", "shade.png", "strokes.png", "strokes.ply"})
    EXPECT_FALSE(fs::exists(before / product)) << product << " written into the current folder";
}

TEST(GenerateCli, ConfigFieldsOutsideTheirRangeExitTwoNamingFieldAndRange) {
  const fs::path dir = test::output_dir("cli_config_ranges");
  const std::string model = write_model(dir).string();
  const std::vector<std::pair<std::string, std::string>> configs = {
      {R"({"strokes": {"r_min": 0.75}})", "strokes.r_min: 0.75 is outside [0.0001, 0.5]"},
      {R"({"strokes": {"r_min": "2 pixels"}})", "strokes.r_min: expected a fraction of the canvas width"},
      {R"({"relief": {"smooth_iterations": 2000000000}})",
       "relief.smooth_iterations: 2000000000 is outside [0, 1000]"},
      {R"({"strokes": {"k": 100000}})", "strokes.k: 100000 is outside [1, 1000]"},
      {R"({"relief": {"profile_samples": 5000}})", "relief.profile_samples: 5000 is outside [0, 32]"},
      {R"({"compose": {"resolution": 100000}})", "compose.resolution: 100000 is outside [0, 8192]"},
      {R"({"maps": {"resolution": 20000}})", "maps.resolution: 20000 is outside [0, 8192]"},
      {R"({"preview": {"light": [0, 0, 1e30]}})", "preview.light: 1e+30 is outside [-100, 100]"},
      {R"({"relief": {"threads": 4294967296}})", "relief.threads: 4294967296 is outside [0, 256]"},
      {R"({"strokes": {"r_min": 0.004, "r_max": 0.003}})", "strokes.r_max must be at least strokes.r_min"},
      {R"({"strokes": {"r_min": "4px", "r_max": "3px"}})", "strokes.r_max must be at least strokes.r_min"},
      {R"({"form": {"depth": 0.9}})", "form.depth: 0.9 is outside [0, 0.5]"},
      {R"({"form": {"compression": 200}})", "form.compression: 200 is outside [0, 100]"},
      {R"({"form": {"mode": "flat"}})", "form.mode: expected one of none, depth"}};
  for (const auto& [text, message] : configs) {
    write_file_atomic(dir / "config.json", text);
    const test::ProgramRun run = relievo("generate '" + model + "' -o '" + (dir / "out").string() +
                                         "' --config '" + (dir / "config.json").string() + "'");
    EXPECT_EQ(run.code, 2) << text;
    EXPECT_EQ(lines(run.err), 1u) << run.err;
    EXPECT_NE(run.err.find(message), std::string::npos) << text << ": " << run.err;
  }
  EXPECT_FALSE(fs::exists(dir / "out"));
}

// A job whose products cannot all be published leaves none of them: here a folder stands where
// relief.glb goes, which the job finds only after every stage (the previews, outline.png, outline.glb
// and strokes.png already written).
TEST(GenerateCli, AFailedJobPublishesNoProduct) {
  const fs::path dir = test::output_dir("cli_generate_all_or_nothing");
  const std::string model = write_model(dir).string();
  fs::create_directories(dir / "out" / "relief.glb");
  write_file_atomic(dir / "out" / "notes.txt", std::string("kept"));
  const test::ProgramRun run =
      relievo("generate '" + model + "' -o '" + (dir / "out").string() + "' --size 64 --quiet");
  EXPECT_EQ(run.code, 3) << run.err;
  EXPECT_EQ(lines(run.err), 1u) << run.err;
  EXPECT_NE(run.err.find("relief.glb"), std::string::npos) << run.err;
  std::vector<std::string> left;
  for (const fs::directory_entry& e : fs::directory_iterator(dir / "out"))
    left.push_back(e.path().filename());
  std::sort(left.begin(), left.end());
  EXPECT_EQ(left, (std::vector<std::string>{"notes.txt", "relief.glb"}));
  for (const fs::directory_entry& e : fs::directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();

  // Once the way is clear the same job publishes everything, beside the files already there.
  fs::remove(dir / "out" / "relief.glb");
  const test::ProgramRun again =
      relievo("generate '" + model + "' -o '" + (dir / "out").string() + "' --size 64 --quiet");
  ASSERT_EQ(again.code, 0) << again.err;
  const nlohmann::json report = read_json(dir / "out" / "report.json");
  for (const nlohmann::json& name : report["files"])
    EXPECT_TRUE(fs::is_regular_file(dir / "out" / name.get<std::string>())) << name;
  EXPECT_TRUE(fs::exists(dir / "out" / "notes.txt"));
  EXPECT_TRUE(report["timings_ms"].contains("meshes"));
  EXPECT_FALSE(report.contains("ms"));
}

TEST(StylesCli, PrintsThePresetsAsJson) {
  const fs::path dir = test::output_dir("cli_styles");
  test::ProgramRun run = relievo("styles");
  ASSERT_EQ(run.code, 0);
  const nlohmann::json presets = nlohmann::json::parse(run.out);
  for (const char* style : {"oil", "knife", "clay", "bronze", "stone"})
    EXPECT_TRUE(presets.contains(style)) << style;
  run = relievo("styles --style clay");
  ASSERT_EQ(run.code, 0);
  const nlohmann::json clay = nlohmann::json::parse(run.out);
  EXPECT_EQ(clay["style"], "clay");
  EXPECT_EQ(clay["form"]["mode"], "depth");
  EXPECT_FLOAT_EQ(clay["form"]["depth"].get<float>(), 0.12f);
  EXPECT_EQ(presets["oil"]["form"]["mode"], "none");
  EXPECT_EQ(presets["knife"]["form"]["mode"], "none");
  EXPECT_FLOAT_EQ(presets["bronze"]["form"]["depth"].get<float>(), 0.11f);
  EXPECT_FLOAT_EQ(presets["stone"]["form"]["depth"].get<float>(), 0.10f);
  // Every preset value lies in its documented range.
  const test::ProgramRun printed = relievo("styles --ranges");
  ASSERT_EQ(printed.code, 0);
  const nlohmann::json ranges = nlohmann::json::parse(printed.out);
  EXPECT_EQ(ranges["strokes"]["r_min"], nlohmann::json::array({0.0001, 0.5}));
  size_t checked = 0;
  // Ranges are [lo, hi] pairs, nested as the preset's objects are (e.g. palette.mood.warm).
  const std::function<void(const nlohmann::json&, const nlohmann::json&, const std::string&)> check =
      [&](const nlohmann::json& value, const nlohmann::json& range, const std::string& where) {
        if (range.is_object()) {
          for (const auto& [key, inner] : range.items()) check(value.at(key), inner, where + "." + key);
          return;
        }
        for (const nlohmann::json& v : value.is_array() ? value : nlohmann::json::array({value})) {
          EXPECT_GE(v.get<double>(), range[0].get<double>()) << where;
          EXPECT_LE(v.get<double>(), range[1].get<double>()) << where;
          ++checked;
        }
      };
  for (const auto& [style, preset] : presets.items()) check(preset, ranges, style);
  EXPECT_GT(checked, 4u * 60u);
  // A printed preset is a valid config.
  write_file_atomic(dir / "clay.json", run.out);
  const test::ProgramRun generate =
      relievo("generate '" + write_model(dir).string() + "' -o '" + (dir / "out").string() +
              "' --size 64 --quiet --config '" + (dir / "clay.json").string() + "'");
  EXPECT_EQ(generate.code, 0) << generate.err;
  EXPECT_EQ(read_json(dir / "out" / "report.json")["style"], "clay");
  // The form options override the preset's form.
  const test::ProgramRun flat =
      relievo("generate '" + write_model(dir).string() + "' -o '" + (dir / "flat").string() +
              "' --size 64 --quiet --style clay --form none");
  EXPECT_EQ(flat.code, 0) << flat.err;
  EXPECT_EQ(read_json(dir / "flat" / "report.json")["form"]["mode"], "none");
  const test::ProgramRun deep =
      relievo("generate '" + write_model(dir).string() + "' -o '" + (dir / "deep").string() +
              "' --size 64 --quiet --style stone --form-depth 0.2 --form-compression 2");
  EXPECT_EQ(deep.code, 0) << deep.err;
  const nlohmann::json deep_report = read_json(dir / "deep" / "report.json");
  EXPECT_NEAR(deep_report["height"]["form"]["max"].get<double>(), 0.2, 1e-5);
  EXPECT_FLOAT_EQ(deep_report["parameters"]["form"]["compression"].get<float>(), 2.0f);
}

}  // namespace
}  // namespace relievo
