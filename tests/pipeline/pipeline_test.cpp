#include "pipeline/pipeline.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "core/error.h"
#include "helpers.h"
#include "pipeline/style_family.h"

namespace relievo {
namespace {

PipelineParams small_params(Style style = Style::oil) {
  PipelineParams params;
  params.style = style;
  params.canvas.width = 96;
  return params;
}

const Mesh& sphere() {
  static const Mesh mesh = test::make_sphere(1.0f, 16, 32, true);
  return mesh;
}

TEST(Pipeline, StopsAfterTheNamedStage) {
  const PipelineResult canvas = run_pipeline(sphere(), small_params(), {.until = Stage::canvas});
  EXPECT_EQ(canvas.last, Stage::canvas);
  EXPECT_EQ(canvas.width, 96);
  EXPECT_GT(canvas.canvas.report.covered_pixels, 0u);
  EXPECT_TRUE(canvas.strokes.strokes.empty());
  EXPECT_TRUE(canvas.timings_ms.count("canvas"));
  EXPECT_FALSE(canvas.timings_ms.count("strokes"));

  const PipelineResult strokes = run_pipeline(sphere(), small_params(), {.until = Stage::strokes});
  EXPECT_EQ(strokes.last, Stage::strokes);
  EXPECT_GT(strokes.strokes.strokes.size(), 10u);
  EXPECT_FALSE(strokes.canvas.canvas.shade.empty()) << "a run that stops at the strokes keeps the G-buffer";
  EXPECT_TRUE(strokes.meshing.meshes.empty());

  const PipelineResult meshes = run_pipeline(sphere(), small_params(), {.until = Stage::meshes});
  EXPECT_EQ(meshes.last, Stage::meshes);
  EXPECT_FALSE(meshes.meshing.meshes.empty());
  EXPECT_TRUE(meshes.canvas.canvas.shade.empty()) << "released before the meshes";
  EXPECT_EQ(meshes.strokes.strokes.size(), strokes.strokes.strokes.size());

  const PipelineResult all = run_pipeline(sphere(), small_params());
  EXPECT_EQ(all.last, Stage::bake);
  EXPECT_FALSE(all.maps.height.empty());
  EXPECT_EQ(all.relief.meshes.size(), meshes.meshing.meshes.size()) << "compose takes the meshes";
  for (Stage stage :
       {Stage::canvas, Stage::strokes, Stage::meshes, Stage::albedo, Stage::compose, Stage::bake})
    EXPECT_TRUE(all.timings_ms.count(std::string(stage_name(stage)))) << stage_name(stage);
}

TEST(Pipeline, AlbedoStageStylesTheColoursOnly) {
  PipelineParams params = small_params(Style::clay);
  params.material = material_preset(Style::clay);
  const PipelineResult raw = run_pipeline(sphere(), params, {.until = Stage::meshes});
  const PipelineResult styled = run_pipeline(sphere(), params, {.until = Stage::albedo});
  ASSERT_EQ(raw.meshing.meshes.size(), styled.meshing.meshes.size());
  ASSERT_FALSE(raw.meshing.meshes.empty());
  const StrokeMesh& a = raw.meshing.meshes.front();
  const StrokeMesh& b = styled.meshing.meshes.front();
  EXPECT_EQ(a.positions, b.positions);
  ASSERT_FALSE(a.colors.empty());
  EXPECT_EQ(b.colors.front(), styled_albedo(params.material, a.colors.front()));
  EXPECT_NE(b.colors.front(), a.colors.front()) << "clay pulls the colours toward its tint";
}

TEST(Pipeline, SeedAndStyleComeFromTheirOneField) {
  PipelineParams params = small_params();
  const PipelineResult a = run_pipeline(sphere(), params, {.until = Stage::strokes});
  const PipelineResult b = run_pipeline(sphere(), small_params(), {.until = Stage::strokes});
  ASSERT_EQ(a.strokes.seeds.size(), b.strokes.seeds.size());
  EXPECT_TRUE(std::equal(a.strokes.seeds.begin(), a.strokes.seeds.end(), b.strokes.seeds.begin(),
                         [](const Seed& x, const Seed& y) { return x.position == y.position; }));
  params.seed = 2;
  const PipelineResult c = run_pipeline(sphere(), params, {.until = Stage::strokes});
  EXPECT_NE(c.strokes.seeds.front().position, b.strokes.seeds.front().position);

  // The style alone sets the relief meshes' height ratio.
  PipelineParams clay = small_params();
  clay.style = Style::clay;
  const PipelineResult oil = run_pipeline(sphere(), small_params(), {.until = Stage::meshes});
  const PipelineResult relief = run_pipeline(sphere(), clay, {.until = Stage::meshes});
  EXPECT_GT(relief.meshing.report.height_max, 20.0f * oil.meshing.report.height_max);
}

TEST(Pipeline, AfterStageSeesEveryStageInOrderAndTheTimerNamesThem) {
  std::vector<Stage> seen;
  std::vector<std::string> begun;
  StageTimer timer([&](const std::string& stage) { begun.push_back(stage); });
  PipelineParams params = small_params();
  params.strokes.shape.direction = DirectionSource::curvature;
  PipelineOptions options{.until = Stage::compose, .timer = &timer};
  options.after_stage = [&](Stage stage, const PipelineResult& so_far) {
    seen.push_back(stage);
    EXPECT_EQ(so_far.last, stage);
  };
  const PipelineResult result = run_pipeline(sphere(), params, options);
  EXPECT_EQ(seen, (std::vector<Stage>{Stage::canvas, Stage::form, Stage::strokes, Stage::meshes,
                                      Stage::albedo, Stage::compose}));
  // Oil has no form base: its stage passes without being timed.
  EXPECT_TRUE(result.form.height.empty());
  EXPECT_EQ(begun,
            (std::vector<std::string>{"curvature", "canvas", "strokes", "meshes", "albedo", "compose"}));
  EXPECT_EQ(result.timings_ms.size(), begun.size());
  EXPECT_EQ(timer.stages().size(), begun.size());
  EXPECT_GE(timer.json()["total"].get<double>(), timer.stages().at("meshes"));
}

TEST(Pipeline, ReliefStylesStandOnAFormBaseTimedAndJudged) {
  PipelineParams params = small_params(Style::clay);
  params.form = form_defaults("clay");
  const PipelineResult result = run_pipeline(sphere(), params);
  ASSERT_FALSE(result.form.height.empty());
  EXPECT_EQ(result.form.height.width, result.width);
  EXPECT_NEAR(result.relief.report.form_max, params.form.depth, 1e-5f);
  EXPECT_GE(result.relief.report.height_max, result.relief.report.form_max);
  EXPECT_TRUE(result.timings_ms.count("form"));
  EXPECT_TRUE(result.timings_ms.count("agreement"));
  EXPECT_GT(result.agreement.gradient_pixels, 0u);
}

TEST(Pipeline, DeterministicForTheSameInput) {
  const PipelineResult a = run_pipeline(sphere(), small_params(Style::bronze));
  const PipelineResult b = run_pipeline(sphere(), small_params(Style::bronze));
  EXPECT_EQ(a.maps.height.pixels, b.maps.height.pixels);
  EXPECT_EQ(pipeline_counts_json(a), pipeline_counts_json(b));
  EXPECT_EQ(pipeline_counts_json(a)["strokes"], a.strokes.strokes.size());
}

TEST(Pipeline, AnEmptyViewIsBadInput) {
  Mesh far = sphere();
  PipelineParams params = small_params();
  params.canvas.camera = Camera{};
  params.canvas.camera->eye = {0.0f, 0.0f, 100.0f};
  params.canvas.camera->target = {0.0f, 0.0f, 200.0f};  // looking away from the model
  params.canvas.camera->width = params.canvas.camera->height = 32;
  EXPECT_THROW(run_pipeline(far, params), InputError);
}

TEST(StyleFamilies, EveryStyleHasOneFamilyAndTheNamesComeFromTheTable) {
  size_t presets = 0;
  for (const StyleFamily& family : style_families()) {
    EXPECT_FALSE(family.name.empty());
    EXPECT_NE(family.run, nullptr);
    presets += family.presets.size();
  }
  EXPECT_EQ(presets, registered_styles().size());
  for (Style style : kAllStyles) EXPECT_EQ(style_family(style).name, "painting");
  EXPECT_EQ(style_names(), (std::vector<std::string>{"oil", "clay", "bronze", "stone", "knife"}));
  EXPECT_EQ(style_list(), "oil, clay, bronze, stone, knife");
}

}  // namespace
}  // namespace relievo
