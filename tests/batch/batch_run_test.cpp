// Real batches: the relievo binary runs manifests of real jobs under GNU parallel, resumes them, reports
// a broken job alone, and writes Slurm array scripts that bash accepts and that run their job.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "batch/contact_sheet.h"
#include "core/png.h"
#include "helpers.h"
#include "run_program.h"

namespace relievo {
namespace {

namespace fs = std::filesystem;

std::string text_of(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

nlohmann::json summary_of(const fs::path& folder) {
  return nlohmann::json::parse(text_of(folder / "batch-summary.json"));
}

std::string model(const char* name) { return std::string(RELIEVO_SOURCE_DIR) + "/models/" + name; }

// Six small jobs of four commands on two models.
std::string six_jobs() {
  return "model,command,options,out\n" + model("spot.ply") + ",generate,--size 96 --style oil,out/spot-oil\n" +
         model("spot.ply") + ",generate,--size 96 --style clay --seed 3,out/spot-clay\n" + model("teapot.ply") +
         ",generate,--size 96 --style stone,out/teapot-stone\n" + model("spot.ply") +
         ",canvas,--size 64,out/spot-canvas\n" + model("teapot.ply") + ",strokes,--size 96,out/teapot-strokes\n" +
         model("spot.ply") + ",meshes,--size 96 --style bronze,out/spot-meshes\n";
}

fs::path write_manifest(const fs::path& dir, const std::string& text, const char* name = "jobs.csv") {
  std::ofstream(dir / name) << text;
  return dir / name;
}

TEST(Batch, RunsSixJobsWithTwoWorkersThenSkipsThemAll) {
  const fs::path dir = test::output_dir("batch_six");
  const fs::path manifest = write_manifest(dir, six_jobs());
  const test::ProgramRun first = test::run_program(RELIEVO_BINARY, {"batch", manifest.string(), "-j", "2"});
  ASSERT_EQ(first.code, 0) << first.err << first.out;
  EXPECT_NE(first.out.find("6 jobs: 6 done, 0 skipped, 0 failed"), std::string::npos) << first.out;
  const nlohmann::json summary = summary_of(dir);
  EXPECT_EQ(summary["done"], 6);
  for (const char* out : {"spot-oil", "spot-clay", "teapot-stone", "spot-canvas", "teapot-strokes", "spot-meshes"})
    EXPECT_TRUE(fs::is_regular_file(dir / "out" / out / "report.json")) << out;
  EXPECT_TRUE(fs::is_regular_file(dir / "out/spot-clay/preview.png"));
  // The contact sheet: six cells, three columns; the first holds the first job's preview.
  const Image<Rgba8> sheet = read_png_rgba(dir / "batch-sheet.png");
  const ContactSheetParams cells;
  EXPECT_EQ(sheet.width, 3 * (cells.tile + cells.gap) + cells.gap);
  EXPECT_EQ(sheet.height, 2 * (cells.tile + cells.gap) + cells.gap);
  const Image<Rgb8> thumb = thumbnail(read_png_rgba(dir / "out/spot-oil/preview.png"), cells.tile, cells.paper);
  const int ox = cells.gap + (cells.tile - thumb.width) / 2, oy = cells.gap + (cells.tile - thumb.height) / 2;
  EXPECT_EQ(Rgb8(sheet(ox + thumb.width / 2, oy + thumb.height / 2)), thumb(thumb.width / 2, thumb.height / 2));
  // GNU parallel logged one try per job.
  std::istringstream log(text_of(dir / "batch-joblog.tsv"));
  size_t tries = 0;
  for (std::string line; std::getline(log, line);) tries += !line.empty();
  EXPECT_EQ(tries, 7u) << "a header and six jobs";

  const auto mtime = fs::last_write_time(dir / "out/spot-oil/report.json");
  const test::ProgramRun second = test::run_program(RELIEVO_BINARY, {"batch", manifest.string(), "-j", "2"});
  ASSERT_EQ(second.code, 0) << second.err;
  EXPECT_NE(second.out.find("6 jobs: 0 done, 6 skipped, 0 failed"), std::string::npos) << second.out;
  EXPECT_EQ(fs::last_write_time(dir / "out/spot-oil/report.json"), mtime) << "a complete job is not run again";
  EXPECT_TRUE(text_of(dir / "batch-jobs.txt").empty());
}

TEST(Batch, ABrokenJobFailsAloneWithItsErrorInTheSummary) {
  const fs::path dir = test::output_dir("batch_broken");
  const fs::path manifest = write_manifest(
      dir, "model,command,options,out\n" + model("spot.ply") + ",canvas,--size 64,a\nmissing.ply,canvas,,b\n" +
               model("teapot.ply") + ",canvas,--size 64,c\n" + model("spot.ply") + ",canvas,--size 3,d\n");
  const test::ProgramRun r = test::run_program(RELIEVO_BINARY, {"batch", manifest.string(), "-j", "2"});
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
  EXPECT_NE(r.err.find("2 of 4 jobs failed"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(dir / "a/report.json"));
  EXPECT_TRUE(fs::exists(dir / "c/report.json"));
  EXPECT_FALSE(fs::exists(dir / "b"));
  const nlohmann::json summary = summary_of(dir);
  EXPECT_EQ(summary["done"], 2);
  ASSERT_EQ(summary["failures"].size(), 2u);
  const nlohmann::json& missing = summary["failures"][0];
  EXPECT_EQ(missing["row"], 3);
  EXPECT_EQ(missing["exit_code"], 2);
  EXPECT_NE(missing["error"].get<std::string>().find("missing.ply"), std::string::npos) << missing.dump();
  EXPECT_EQ(summary["failures"][1]["exit_code"], 1) << "--size 3 is a usage error of the job";
  EXPECT_NE(r.out.find("failed: row 3 (b): relievo: error:"), std::string::npos) << r.out;
}

TEST(Batch, SlurmArrayScriptHoldsOneIndexPerJobAndRunsIt) {
  const fs::path dir = test::output_dir("batch_slurm");
  const fs::path manifest = write_manifest(dir, six_jobs());
  const fs::path folder = dir / "cluster";
  const test::ProgramRun r = test::run_program(
      RELIEVO_BINARY, {"batch", manifest.string(), "--runner", "slurm", "--dry-run", "-o", folder.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  const fs::path script = folder / "relievo-batch.sbatch";
  ASSERT_TRUE(fs::is_regular_file(script));
  EXPECT_EQ(test::run_program("bash", {"-n", script.string()}).code, 0);
  const std::string text = text_of(script);
  EXPECT_NE(text.find("#SBATCH --array=0-5\n"), std::string::npos) << text;
  EXPECT_NE(text.find("#SBATCH --mem="), std::string::npos);
  const std::regex index(R"(\n  ([0-9]+)\) )");
  size_t indices = 0;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), index); it != std::sregex_iterator(); ++it) {
    EXPECT_EQ(std::stoul((*it)[1]), indices);
    ++indices;
  }
  EXPECT_EQ(indices, 6u);
  EXPECT_FALSE(fs::exists(dir / "out")) << "a dry run runs nothing";
  // Index 3 of the array is the fourth row: the canvas of Spot.
  const test::ProgramRun job = test::run_program_line("env", "SLURM_ARRAY_TASK_ID=3 bash " + test::shell_quoted(script.string()));
  EXPECT_EQ(job.code, 0) << job.err;
  EXPECT_TRUE(fs::exists(dir / "out/spot-canvas/report.json"));
  EXPECT_FALSE(fs::exists(dir / "out/spot-oil"));
  EXPECT_NE(test::run_program_line("env", "SLURM_ARRAY_TASK_ID=6 bash " + test::shell_quoted(script.string())).code,
            0);
}

TEST(Batch, BadManifestsExitTwoWithOneLineAndWriteNothing) {
  const fs::path dir = test::output_dir("batch_bad");
  const struct {
    const char* name;
    std::string text;
    const char* expected;
  } cases[] = {
      {"header.csv", "model,cmd,options,out\na,generate,,o\n", "header.csv:1: the header"},
      {"unknown.csv", "model,command,options,out\na,frobnicate,,o\n", "unknown.csv:2: 'frobnicate' is not"},
      {"batch.csv", "model,command,options,out\na,batch,,o\n", "batch.csv:2: 'batch' is not"},
      {"broken.json", "[{\"model\": \"a\",", "broken.json: not valid JSON"},
  };
  for (const auto& c : cases) {
    const fs::path folder = dir / (std::string(c.name) + "-out");
    const test::ProgramRun r = test::run_program(
        RELIEVO_BINARY, {"batch", write_manifest(dir, c.text, c.name).string(), "-o", folder.string()});
    EXPECT_EQ(r.code, 2) << c.name << ": " << r.err;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
    EXPECT_FALSE(fs::exists(folder)) << c.name;
  }
  const test::ProgramRun missing = test::run_program(RELIEVO_BINARY, {"batch", (dir / "none.csv").string()});
  EXPECT_EQ(missing.code, 2) << missing.err;
  const test::ProgramRun usage = test::run_program(RELIEVO_BINARY, {"batch", "x.csv", "--runner", "cron"});
  EXPECT_EQ(usage.code, 1) << usage.err;
}

}  // namespace
}  // namespace relievo
