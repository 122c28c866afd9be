#include "export/generate.h"

#include <algorithm>
#include <future>
#include <string>

#include "compose/bake.h"
#include "compose/compose.h"
#include "compose/srgb.h"
#include "core/error.h"
#include "core/file_io.h"
#include "core/parallel.h"
#include "core/png.h"
#include "core/progress.h"
#include "core/report.h"
#include "export/outline_glb.h"
#include "export/relief_glb.h"
#include "export/solid.h"
#include "form/form_agreement.h"
#include "form/form_base.h"
#include "mesh/curvature.h"
#include "mesh/load.h"
#include "relief/build_meshes.h"
#include "render/outline_render.h"
#include "render/preview.h"
#include "strokes/make_strokes.h"
#include "strokes/planar_render.h"
#include "strokes/poisson_sampler.h"

#ifndef RELIEVO_VERSION
#define RELIEVO_VERSION "0.0.0"
#endif

namespace relievo {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json vec3_json(glm::vec3 v) {
  return {v.x, v.y, v.z};
}

void check_params(const GenerateParams& p) {
  const auto fail = [](const std::string& why) { throw InputError("parameters", why); };
  if (p.turntable < 0 || p.turntable > 3600) fail("turntable must be in [0, 3600]");
  if (p.preview.shadow_max < 1) fail("preview.shadow_max must be at least 1");
  if (p.outline.bands < 2) fail("outline.bands must be at least 2");
  if (!(p.outline.hull.t_min >= 0.0f) || !(p.outline.hull.t_max >= 0.0f))
    fail("outline widths must be non-negative");
  const Material& m = p.material.shading;
  if (!(m.shininess > 0.0f) || !(m.ambient >= 0.0f) || !(m.diffuse >= 0.0f) || !(m.specular >= 0.0f))
    fail("material: shininess must be positive, ambient/diffuse/specular non-negative");
  if (!(p.material.tint_amount >= 0.0f && p.material.tint_amount <= 1.0f))
    fail("material.tint_amount must be in [0, 1]");
  if (p.compose.resolution < 0 || p.bake.resolution < 0) fail("map resolutions must be non-negative");
  if (p.solid && (!(p.solid_params.width_mm > 0.0f) || !(p.solid_params.base_mm > 0.0f) ||
                  !(p.solid_params.relief_scale > 0.0f) || p.solid_params.max_cells < 1))
    fail("solid: width_mm, base_mm and relief_scale must be positive, solid_cells at least 1");
}

// Records the wall time of each stage and shows it on the progress line.
class Stages {
 public:
  Stages(Progress* progress) : progress_(progress) {}
  void begin(const std::string& name) {
    name_ = name;
    progress_->stage(name);
    clock_.lap_ms();
  }
  void end() { ms_[name_] = ms_.value(name_, 0.0) + clock_.lap_ms(); }
  json& ms() { return ms_; }

 private:
  Progress* progress_;
  Stopwatch clock_;
  std::string name_;
  json ms_ = json::object();
};

// The canvas layers the form was computed from, kept to judge the finished relief against.
struct FormStage {
  FormResult form;
  Image<float> depth;
  Image<int32_t> object_id;
  bool on = false;
};

// The baked heights (decoded) at the canvas's pixel centres, compared with the canvas nearness.
Agreement relief_agreement(const ReliefMaps& maps, const FormStage& stage, float step_threshold) {
  Image<float> height(stage.depth.width, stage.depth.height);
  const float to_map = float(maps.height.width) / float(stage.depth.width);
  for (int j = 0; j < height.height; ++j)
    for (int i = 0; i < height.width; ++i) {
      const glm::vec2 p((float(i) + 0.5f) * to_map, (float(j) + 0.5f) * to_map);
      const int x = std::clamp(int(p.x), 0, maps.height.width - 1),
                y = std::clamp(int(p.y), 0, maps.height.height - 1);
      height(i, j) = maps.height_at(x, y);
    }
  AgreementParams params;
  params.step_threshold = step_threshold;
  return form_agreement(height, stage.depth, stage.object_id, params);
}

json form_report_json(const FormParams& params, const FormStage& stage, const Agreement& agreement) {
  if (!stage.on) return {{"mode", "none"}};
  const FormReport& r = stage.form.report;
  return {{"mode", "depth"},
          {"depth", params.depth},
          {"max", r.max_height},
          {"covered_pixels", r.covered_pixels},
          {"step_edges", r.step_edges},
          {"clamped_pixels", r.clamped_pixels},
          {"iterations", r.iterations},
          {"residual", r.residual},
          {"converged", r.converged},
          {"agreement", agreement.gradient_cosine},
          {"rank_correlation", agreement.spearman}};
}

}  // namespace

std::string relievo_version() {
  return RELIEVO_VERSION;
}

GenerateResult generate(const fs::path& model_path, const fs::path& folder, const GenerateParams& params_in,
                        const GenerateOptions& options) {
  Stopwatch total;
  check_params(params_in);
  GenerateParams params = params_in;
  params.relief.style = params.style;
  params.strokes.seed = params.seed;
  Progress progress("generate", progress_wanted(options.quiet));
  Stages stages(&progress);

  stages.begin("load");
  const LoadedMesh loaded = load_mesh(model_path);
  const Verbosity verbosity{options.quiet};
  if (!loaded.report.had_colors) warn(verbosity, missing_colors_warning(model_path));
  for (const std::string& warning : loaded.report.warnings)
    warn(verbosity, model_path.string() + ": " + warning);
  stages.end();

  // The G-buffer is needed only to make the strokes: free it before the memory-hungry stages.
  Camera camera;
  int width = 0, height = 0;
  StrokeSet strokes;
  FormStage form;
  {
    stages.begin("canvas");
    CanvasParams canvas_params = params.canvas;
    std::vector<glm::vec3> directions;
    if (params.strokes.shape.direction == DirectionSource::curvature) {
      directions = principal_directions(loaded.mesh);
      canvas_params.principal_directions = &directions;
    }
    CanvasResult canvas = render_canvas(loaded.mesh, canvas_params);
    stages.end();
    form.on = params.form.mode != FormMode::none;
    if (form.on) {
      stages.begin("form");
      form.form = form_base(canvas.canvas, params.form);
      stages.end();
    }
    camera = canvas.camera;
    width = canvas.canvas.width;
    height = canvas.canvas.height;
    stages.begin("strokes");
    strokes = make_strokes(canvas.canvas, params.strokes);
    release_sampler_scratch();  // sampled once per job: its scratch memory is better used by later stages
    stages.end();
    if (form.on) {
      form.depth = std::move(canvas.canvas.depth);
      form.object_id = std::move(canvas.canvas.object_id);
    }
  }

  // The input is good: from here on files are written. Work that needs only the model or the strokes
  // (outline render, outline.glb, planar render) runs on a side lane beside the relief chain, which
  // leaves a core idle in its single-threaded stages.
  ensure_directory(folder);
  OutlineGlbParams outline_glb;
  outline_glb.hull = params.outline.hull;
  outline_glb.surface_color = params.outline.base_color;
  outline_glb.outline_color = params.outline.outline_color;
  PlanarParams planar_params = params.planar;
  planar_params.seed = params.seed;
  json side_ms = json::object();
  std::future<void> model_lane = std::async(std::launch::async, [&] {
    Stopwatch clock;
    write_png(folder / "outline.png", render_outline(loaded.mesh, camera, params.outline).image);
    side_ms["outline"] = clock.lap_ms();
    write_outline_glb(folder / "outline.glb", loaded.mesh, outline_glb);
    side_ms["outline_glb"] = clock.lap_ms();
    const PlanarRender planar = render_planar(strokes.strokes, width, height, planar_params);
    Image<Rgb8> image(width, height);
    for (size_t k = 0; k < image.pixels.size(); ++k) image.pixels[k] = to_srgb8(planar.color.pixels[k]);
    write_png(folder / "strokes.png", image);
    side_ms["strokes_render"] = clock.lap_ms();
  });

  stages.begin("meshes");
  MeshingResult meshing = build_stroke_meshes(strokes.strokes, strokes.groups, width, height, params.relief);
  for (StrokeMesh& mesh : meshing.meshes)
    for (glm::vec3& c : mesh.colors) c = styled_albedo(params.material, c);
  stages.end();

  stages.begin("compose");
  const Relief relief = compose(std::move(meshing.meshes), {width, height}, params.compose,
                                form.on ? &form.form.height : nullptr);
  stages.end();

  stages.begin("bake");
  const ReliefMaps maps = bake(relief, params.bake);
  stages.end();
  Agreement agreement;
  if (form.on) {
    stages.begin("agreement");
    agreement = relief_agreement(maps, form, params.form.step_threshold);
    stages.end();
  }

  // The glTF files of the relief on a second side lane, beside the previews.
  ReliefGlbParams relief_glb = params.relief_glb;
  relief_glb.canvas_color = params.compose.canvas_color;
  ReliefGlbReport relief_report;
  json solid_json = nullptr;
  json export_ms = json::object();
  std::future<void> relief_lane = std::async(std::launch::async, [&] {
    Stopwatch clock;
    relief_report = write_relief_glb(folder / "relief.glb", relief, params.material,
                                     params.maps ? &maps : nullptr, relief_glb);
    export_ms["relief_glb"] = clock.lap_ms();
    if (!params.solid) return;
    const SolidMesh solid = relief_solid(relief.height, relief.aspect, params.solid_params);
    const GlbReport solid_report = write_solid_glb(folder / "relief_solid.glb", solid, params.material);
    solid_json = {{"vertices", solid.positions.size()},
                  {"triangles", solid.triangles.size()},
                  {"volume_mm3", signed_volume(solid) * 1e9},
                  {"closed", is_closed_manifold(solid)},
                  {"bytes", solid_report.bytes}};
    export_ms["solid_glb"] = clock.lap_ms();
  });

  stages.begin("preview");
  params.preview.light = light_from_offset(params.light_offset, maps.aspect);
  const Preview preview = render_preview(maps, params.material.shading, params.preview);
  std::vector<Image<Rgb8>> turntable;
  for (const glm::vec3& light : turntable_lights(params.preview.light, maps.aspect, params.turntable)) {
    PreviewParams frame = params.preview;
    frame.light = light;
    turntable.push_back(render_preview(maps, params.material.shading, frame).image);
  }
  stages.end();

  stages.begin("write_maps");
  struct PngJob {
    std::string name;
    const Image<Rgb8>* rgb = nullptr;
    const Image<uint16_t>* grey16 = nullptr;
  };
  std::vector<PngJob> pngs = {{"height.png", nullptr, &maps.height},
                              {"normal.png", &maps.normal, nullptr},
                              {"albedo.png", &maps.albedo, nullptr},
                              {"preview.png", &preview.image, nullptr}};
  for (size_t k = 0; k < turntable.size(); ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "preview_%03zu.png", k);
    pngs.push_back({name, &turntable[k], nullptr});
  }
  parallel_for(pngs.size(), 0, [&](size_t k) {
    const PngJob& job = pngs[k];
    if (job.grey16) {
      write_png16(folder / job.name, *job.grey16);
    } else {
      write_png(folder / job.name, *job.rgb);
    }
  });
  stages.end();

  stages.begin("join");
  model_lane.get();  // rethrows a side lane's failure
  relief_lane.get();
  stages.end();
  GenerateResult result;
  for (const PngJob& job : pngs) result.files.push_back(folder / job.name);
  for (const char* name : {"strokes.png", "outline.png", "relief.glb", "outline.glb"})
    result.files.push_back(folder / name);
  if (params.solid) result.files.push_back(folder / "relief_solid.glb");
  progress.finish();

  json& report = result.report;
  report["version"] = relievo_version();
  report["model"] = model_path.string();
  report["style"] = std::string(style_name(params.style));
  report["seed"] = params.seed;
  report["load"] = load_report_json(loaded.report);
  json skipped = json::object();
  for (const auto& [reason, count] : meshing.report.skipped) skipped[reason] = count;
  report["counts"] = {{"model_vertices", loaded.report.vertices},
                      {"model_faces", loaded.report.faces},
                      {"seeds", strokes.seeds.size()},
                      {"strokes", strokes.strokes.size()},
                      {"groups", strokes.groups.size()},
                      {"meshed", meshing.report.meshed},
                      {"meshes", meshing.report.meshes},
                      {"skipped", skipped},
                      {"skipped_total", meshing.report.skipped_total()},
                      {"vertices", relief.report.vertices},
                      {"triangles", relief.report.triangles},
                      {"painted_pixels", maps.report.painted_pixels}};
  report["height"] = {{"mean", maps.report.height_mean},
                      {"max", maps.report.height_max},
                      {"form", {{"max", relief.report.form_max}}},
                      {"strokes", {{"mean", relief.report.strokes_mean}, {"max", relief.report.strokes_max}}},
                      {"total", {{"max", relief.report.height_max}}}};
  report["form"] = form_report_json(params.form, form, agreement);
  report["maps"] = {{"width", maps.report.width},
                    {"height", maps.report.height},
                    {"height_scale", maps.height_scale},
                    {"pixel_size", maps.cell}};
  report["preview"] = {{"light_position", vec3_json(params.preview.light)},
                       {"shadowed_pixels", preview.report.shadowed_pixels},
                       {"turntable", params.turntable}};
  report["relief_glb"] = {{"nodes", relief_report.nodes},
                          {"vertices", relief_report.vertices},
                          {"triangles", relief_report.triangles},
                          {"form_vertices", relief_report.form_vertices},
                          {"form_triangles", relief_report.form_triangles},
                          {"form_error", relief_report.form_error},
                          {"bytes", relief_report.bytes}};
  if (!solid_json.is_null()) report["solid"] = solid_json;
  report["parameters"] = params_to_json(params);
  json files = json::array();
  for (const fs::path& file : result.files) files.push_back(file.filename().string());
  files.push_back("report.json");
  report["files"] = files;
  for (const auto& [stage, ms] : side_ms.items()) stages.ms()[stage] = ms;
  for (const auto& [stage, ms] : export_ms.items()) stages.ms()[stage] = ms;
  if (form.on) {
    stages.ms()["form_gradients"] = form.form.report.gradient_ms;
    stages.ms()["form_dct"] = form.form.report.dct_ms;
    stages.ms()["form_solve"] = form.form.report.solve_ms;
  }
  stages.ms()["total"] = total.elapsed_ms();
  report["ms"] = stages.ms();
  report["peak_memory_mib"] = peak_memory_mib();
  write_json(folder / "report.json", report);
  result.files.push_back(folder / "report.json");
  return result;
}

}  // namespace relievo
