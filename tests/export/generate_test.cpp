#include "export/generate.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "core/file_io.h"
#include "core/png.h"
#include "core/report.h"
#include "export/gltf_reader.h"
#include "helpers.h"
#include "mesh/load.h"
#include "pipeline/pipeline.h"

namespace relievo {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// A painted sphere as an OBJ with vertex colours (red on one half), the kind of file users bring.
fs::path write_sphere_obj(const fs::path& dir) {
  const Mesh sphere = test::make_sphere(1.0f, 24, 48, true);
  std::ostringstream obj;
  for (size_t i = 0; i < sphere.positions.size(); ++i) {
    const glm::vec3 p = sphere.positions[i];
    const glm::vec4 c = sphere.colors[i];
    obj << "v " << p.x << ' ' << p.y << ' ' << p.z << ' ' << c.r << ' ' << (0.4f + 0.3f * p.y) << ' ' << c.b
        << '\n';
  }
  for (const glm::uvec3& t : sphere.triangles)
    obj << "f " << t.x + 1 << ' ' << t.y + 1 << ' ' << t.z + 1 << '\n';
  write_file_atomic(dir / "sphere.obj", obj.str());
  return dir / "sphere.obj";
}

GenerateParams small_params(Style style) {
  GenerateParams params = style_preset(style);
  params.canvas.width = 160;
  return params;
}

json without_timings(json report) {
  report.erase("timings_ms");
  report.erase("peak_memory_mib");
  return report;
}

TEST(Generate, WritesEveryProductWithAConsistentReport) {
  const fs::path dir = test::output_dir("generate_all");
  const fs::path model = write_sphere_obj(dir);
  GenerateParams params = small_params(Style::clay);
  params.turntable = 3;
  params.solid = true;
  params.maps = true;
  GenerateOptions quiet;
  quiet.quiet = true;
  const GenerateResult result = generate(model, dir / "out", params, quiet);
  for (const char* name :
       {"relief.glb", "outline.glb", "height.png", "normal.png", "albedo.png", "preview.png", "strokes.png",
        "outline.png", "report.json", "preview_000.png", "preview_002.png", "relief_solid.glb"})
    EXPECT_TRUE(fs::exists(dir / "out" / name)) << name;
  EXPECT_EQ(result.files.back().filename(), "report.json");

  const json report = read_json(dir / "out" / "report.json");
  EXPECT_EQ(report["style"], "clay");
  EXPECT_EQ(report["seed"], 1);
  EXPECT_EQ(report["version"], relievo_version());
  EXPECT_EQ(report["load"]["format"], "obj");
  EXPECT_TRUE(report["load"]["had_colors"].get<bool>());
  EXPECT_EQ(report["load"]["faces"], report["counts"]["model_faces"]);
  const json& counts = report["counts"];
  EXPECT_GT(counts["seeds"].get<size_t>(), 50u);
  EXPECT_EQ(counts["seeds"], counts["strokes"]);
  EXPECT_LE(counts["groups"].get<size_t>(), counts["strokes"].get<size_t>());
  EXPECT_GT(counts["meshed"].get<size_t>(), 0u);
  EXPECT_LE(counts["meshed"].get<size_t>(), counts["groups"].get<size_t>());
  EXPECT_GT(counts["triangles"].get<size_t>(), counts["meshes"].get<size_t>());
  EXPECT_GT(report["height"]["mean"].get<float>(), 0.0f);
  EXPECT_GE(report["height"]["max"].get<float>(), report["height"]["mean"].get<float>());
  EXPECT_TRUE(report["solid"]["closed"].get<bool>());
  EXPECT_GT(report["solid"]["volume_mm3"].get<double>(), 0.0);
  for (const char* stage : {"load", "canvas", "strokes", "meshes", "albedo", "compose", "bake", "preview",
                            "write_maps", "outline", "relief_glb", "solid_glb", "total"})
    EXPECT_TRUE(report["timings_ms"].contains(stage)) << stage;
  EXPECT_FALSE(report.contains("ms"));
  EXPECT_GT(report["peak_memory_mib"].get<double>(), 0.0);
  EXPECT_EQ(report["parameters"], params_to_json(params));

  // Maps at the canvas size, and the height scale recorded: the 16-bit maximum decodes to height.max.
  const Image<uint16_t> height = read_png16(dir / "out" / "height.png");
  EXPECT_EQ(height.width, 160);
  EXPECT_EQ(report["maps"]["width"], 160);
  uint16_t top = 0;
  for (uint16_t v : height.pixels) top = std::max(top, v);
  EXPECT_NEAR(float(top) / 65535.0f * report["maps"]["height_scale"].get<float>(),
              report["height"]["max"].get<float>(), 1e-6f);
  // The relief glTF holds what the report counts.
  const tinygltf::Model gltf = test::read_glb(dir / "out" / "relief.glb");
  const int strokes = test::mesh_of_node(gltf, "strokes");
  ASSERT_GE(strokes, 0);
  EXPECT_EQ(
      gltf.accessors.at(size_t(gltf.meshes.at(size_t(strokes)).primitives.at(0).attributes.at("POSITION")))
          .count,
      counts["vertices"].get<size_t>());
}

TEST(Generate, SameSeedGivesIdenticalBytes) {
  const fs::path dir = test::output_dir("generate_determinism");
  const fs::path model = write_sphere_obj(dir);
  GenerateParams params = small_params(Style::oil);
  params.turntable = 2;
  params.relief_glb.split_groups = true;
  GenerateOptions quiet;
  quiet.quiet = true;
  const GenerateResult a = generate(model, dir / "a", params, quiet);
  params.relief.threads = 1;  // the thread count must not matter either
  const GenerateResult b = generate(model, dir / "b", params, quiet);
  params.relief.threads = 0;
  ASSERT_EQ(a.files.size(), b.files.size());
  for (const fs::path& file : a.files) {
    const std::string name = file.filename().string();
    if (name == "report.json") {
      json ra = without_timings(read_json(dir / "a" / name)),
           rb = without_timings(read_json(dir / "b" / name));
      ra["parameters"]["relief"].erase("threads");
      rb["parameters"]["relief"].erase("threads");
      EXPECT_EQ(ra, rb);
    } else {
      EXPECT_EQ(read_file(dir / "a" / name), read_file(dir / "b" / name)) << name;
    }
  }
  // Another seed changes the strokes.
  params.seed = 2;
  generate(model, dir / "c", params, quiet);
  EXPECT_NE(read_file(dir / "a" / "strokes.png"), read_file(dir / "c" / "strokes.png"));
}

TEST(Generate, ReliefStylesStandFiftyTimesHigherThanOil) {
  const fs::path dir = test::output_dir("generate_heights");
  const fs::path model = write_sphere_obj(dir);
  GenerateOptions quiet;
  quiet.quiet = true;
  const GenerateResult oil = generate(model, dir / "oil", small_params(Style::oil), quiet);
  const GenerateResult clay = generate(model, dir / "clay", small_params(Style::clay), quiet);
  // The strokes' own heights, above the form base clay stands on.
  const float ratio = clay.report["height"]["strokes"]["mean"].get<float>() /
                      oil.report["height"]["strokes"]["mean"].get<float>();
  EXPECT_GT(ratio, 20.0f);
  EXPECT_LT(ratio, 80.0f);
}

TEST(Generate, ClayStandsOnAFormBaseThatFollowsTheModel) {
  const fs::path dir = test::output_dir("generate_form");
  const fs::path model = fs::path(RELIEVO_SOURCE_DIR) / "models" / "spot.ply";
  GenerateParams params = style_preset(Style::clay);
  params.canvas.width = 512;  // the agreement needs strokes small against the cow's parts
  params.canvas.framing.yaw_degrees = 150.0f;
  GenerateOptions quiet;
  quiet.quiet = true;
  const GenerateResult clay = generate(model, dir / "clay", params, quiet);
  const json& height = clay.report["height"];
  const float form_max = height["form"]["max"].get<float>(), total_max = height["total"]["max"].get<float>();
  EXPECT_NEAR(form_max, params.form.depth, 1e-4f);  // relief units: canvas widths
  EXPECT_GE(total_max, form_max);
  EXPECT_GT(height["strokes"]["mean"].get<float>(), 0.0f);
  EXPECT_GE(height["strokes"]["max"].get<float>(), height["strokes"]["mean"].get<float>());
  EXPECT_LE(total_max, form_max + height["strokes"]["max"].get<float>() + 1e-5f);
  const json& form = clay.report["form"];
  EXPECT_EQ(form["mode"], "depth");
  EXPECT_TRUE(form["converged"].get<bool>());
  // The finished relief rises where the cow comes nearer.
  EXPECT_GE(form["agreement"].get<double>(), 0.6);
  EXPECT_GE(form["rank_correlation"].get<double>(), -1.0);
  EXPECT_LE(form["rank_correlation"].get<double>(), 1.0);
  EXPECT_TRUE(clay.report["timings_ms"].contains("form"));
  EXPECT_TRUE(clay.report["timings_ms"].contains("form_solve"));
  // The base mesh of relief.glb is far smaller than the pixel grid.
  EXPECT_GT(clay.report["relief_glb"]["form_triangles"].get<size_t>(), 0u);
  EXPECT_LT(clay.report["relief_glb"]["form_triangles"].get<size_t>(), 512u * 512u / 8u);

  // Oil has no form: no base, and the heights are the strokes' alone.
  params = style_preset(Style::oil);
  params.canvas.width = 160;
  const GenerateResult oil = generate(model, dir / "oil", params, quiet);
  EXPECT_EQ(oil.report["form"]["mode"], "none");
  EXPECT_EQ(oil.report["height"]["form"]["max"].get<float>(), 0.0f);
  EXPECT_EQ(oil.report["relief_glb"]["form_triangles"].get<size_t>(), 0u);
}

// The finished reliefs (strokes on) of three models rise where the model comes nearer: the gradient
// agreement of form_agreement.h at 1024², each model in its default view (Spot three-quarters from the
// front), for every relief style.
TEST(Generate, ReliefsOfThreeModelsFollowTheirDepth) {
  std::vector<std::pair<fs::path, float>> models = {
      {fs::path(RELIEVO_SOURCE_DIR) / "models" / "spot-textured" / "spot_painted.obj", 150.0f}};
  const fs::path shared = test::shared_models_dir();
  if (!shared.empty())
    for (const char* name : {"stanford-bunny.obj", "suzanne.obj"}) models.push_back({shared / name, 0.0f});
  for (const auto& [path, yaw] : models) {
    const Mesh mesh = load_mesh(path).mesh;
    for (const Style style : {Style::clay, Style::bronze, Style::stone}) {
      GenerateParams params = style_preset(style);
      params.canvas.width = 1024;
      params.canvas.framing.yaw_degrees = yaw;
      resolve_lengths(&params);
      const PipelineResult run = run_pipeline(mesh, params);
      SCOPED_TRACE(path.filename().string() + " " + std::string(style_name(style)));
      EXPECT_GE(run.agreement.gradient_cosine, 0.6);
      EXPECT_GT(run.agreement.spearman, 0.2);
      RecordProperty(path.stem().string() + "_" + std::string(style_name(style)),
                     std::to_string(run.agreement.gradient_cosine));
    }
  }
  if (shared.empty()) GTEST_SKIP() << "shared models folder absent: only Spot was measured";
}

TEST(Generate, CurvatureDirectionsFollowThePrincipalDirections) {
  const fs::path dir = test::output_dir("generate_curvature");
  const fs::path model = write_sphere_obj(dir);
  GenerateOptions quiet;
  quiet.quiet = true;
  GenerateParams contour = small_params(Style::oil);
  GenerateParams curvature = contour;
  curvature.strokes.shape.direction = DirectionSource::curvature;
  generate(model, dir / "contour", contour, quiet);
  generate(model, dir / "curvature", curvature, quiet);
  // Without the principal-direction layer the strokes would fall back to the contour field.
  EXPECT_NE(read_file(dir / "contour" / "strokes.png"), read_file(dir / "curvature" / "strokes.png"));
}

TEST(Generate, BadInputWritesNothing) {
  const fs::path dir = test::output_dir("generate_bad");
  GenerateOptions quiet;
  quiet.quiet = true;
  EXPECT_THROW(generate(dir / "missing.obj", dir / "out", small_params(Style::oil), quiet), InputError);
  EXPECT_FALSE(fs::exists(dir / "out"));
  GenerateParams bad = small_params(Style::oil);
  bad.turntable = -1;
  EXPECT_THROW(generate(write_sphere_obj(dir), dir / "out", bad, quiet), InputError);
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(GenerateParams, PresetsRoundTripThroughJson) {
  for (Style style : kAllStyles) {
    const GenerateParams preset = style_preset(style);
    GenerateParams read = style_preset(Style::oil);
    const json j = params_to_json(preset);
    Style named = Style::oil;
    ASSERT_TRUE(config_style(j, "preset", &named));
    EXPECT_EQ(named, style);
    read = style_preset(named);
    apply_params_json(j, "preset", &read);
    EXPECT_EQ(params_to_json(read), j);
  }
  const json presets = builtin_presets();
  EXPECT_EQ(presets.size(), kAllStyles.size());
  EXPECT_GT(presets["oil"]["material"]["shininess"].get<float>(),
            presets["clay"]["material"]["shininess"].get<float>());
}

TEST(GenerateParams, ConfigOverridesOnlyWhatItNames) {
  GenerateParams params = style_preset(Style::stone);
  apply_params_json(
      json::parse(R"({"seed": 9, "canvas": {"size": 300}, "material": {"tint": [0.1, 0.2, 0.3]}})"),
      "config.json", &params);
  EXPECT_EQ(params.seed, 9u);
  EXPECT_EQ(params.canvas.width, 300);
  EXPECT_EQ(params.material.tint, glm::vec3(0.1f, 0.2f, 0.3f));
  EXPECT_EQ(params.material.pbr_roughness, style_preset(Style::stone).material.pbr_roughness);
}

TEST(GenerateParams, BadConfigsAreInputErrorsNamingTheKey) {
  const auto message = [](const char* text) {
    GenerateParams params = style_preset(Style::oil);
    try {
      apply_params_json(json::parse(text), "config.json", &params);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message(R"({"canvas": {"sise": 3}})"), "config.json: canvas.sise: unknown parameter");
  EXPECT_EQ(message(R"({"canvas": {"size": "big"}})"), "config.json: canvas.size: expected an integer");
  EXPECT_EQ(message(R"({"relief": {"profile": "cone"}})"),
            "config.json: relief.profile: expected one of ellipse, poisson");
  EXPECT_EQ(message(R"({"material": {"tint": [1, 2]}})"),
            "config.json: material.tint: expected an array of three numbers");
  EXPECT_EQ(message(R"({"style": "wood"})").rfind("config.json: style: unknown style", 0), 0u);
  EXPECT_EQ(message(R"([1, 2])"), "config.json: expected a JSON object of parameters");
  EXPECT_EQ(message(R"({"seed": -4})"), "config.json: seed: expected a non-negative integer");
  EXPECT_EQ(message(R"({"form": {"depth": 0.9}})"), "config.json: form.depth: 0.9 is outside [0, 0.5]");
  EXPECT_EQ(message(R"({"form": {"compression": -1}})"),
            "config.json: form.compression: -1 is outside [0, 100]");
  EXPECT_EQ(message(R"({"form": {"mode": "flat"}})"), "config.json: form.mode: expected one of none, depth");
  EXPECT_EQ(message(R"({"form": {"mode": "depth", "depth": 0.2, "compression": 3}})"), "no error");
}

}  // namespace
}  // namespace relievo
