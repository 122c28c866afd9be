#include "export/generate.h"

#include <cstdio>
#include <future>
#include <optional>
#include <string>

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
#include "mesh/load.h"
#include "pipeline/pipeline.h"
#include "pipeline/stage_timer.h"
#include "pipeline/staged_folder.h"
#include "render/outline_render.h"
#include "render/preview.h"
#include "strokes/planar_render.h"

#ifndef RELIEVO_VERSION
#define RELIEVO_VERSION "0.0.0"
#endif

namespace relievo {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

LoadedMesh load_model(const fs::path& path, const Verbosity& verbosity, StageTimer& timer) {
  timer.begin("load");
  LoadedMesh loaded = load_mesh_warning(path, verbosity);
  timer.end();
  return loaded;
}

// Work that needs only the model or the strokes (outline render, outline.glb, planar render) runs on a
// side lane beside the relief chain, which leaves a core idle in its single-threaded stages.
std::future<json> start_model_lane(const Mesh& model, const PipelineResult& run, const GenerateParams& params,
                                   const fs::path& folder) {
  return std::async(std::launch::async, [&model, &run, &params, folder] {
    json ms = json::object();
    Stopwatch clock;
    write_png(folder / "outline.png", render_outline(model, run.canvas.camera, params.outline).image);
    ms["outline"] = clock.lap_ms();
    OutlineGlbParams outline_glb;
    outline_glb.hull = params.outline.hull;
    outline_glb.surface_color = params.outline.base_color;
    outline_glb.outline_color = params.outline.outline_color;
    write_outline_glb(folder / "outline.glb", model, outline_glb);
    ms["outline_glb"] = clock.lap_ms();
    const PlanarRender planar =
        render_planar(run.strokes.strokes, run.width, run.height, params.planar, params.seed);
    Image<Rgb8> image(run.width, run.height);
    for (size_t k = 0; k < image.pixels.size(); ++k) image.pixels[k] = to_srgb8(planar.color.pixels[k]);
    write_png(folder / "strokes.png", image);
    ms["strokes_render"] = clock.lap_ms();
    return ms;
  });
}

// What the relief lane reports: relief.glb's counts and, with --solid, the solid's.
struct ReliefLaneReport {
  ReliefGlbReport relief_glb;
  json solid = nullptr;
  json ms = json::object();
};

// The glTF files of the relief on a second side lane, beside the previews.
std::future<ReliefLaneReport> start_relief_lane(const PipelineResult& run, const GenerateParams& params,
                                                const fs::path& folder) {
  return std::async(std::launch::async, [&run, &params, folder] {
    ReliefLaneReport lane;
    Stopwatch clock;
    lane.relief_glb =
        write_relief_glb(folder / "relief.glb", run.relief, params.material,
                         params.maps ? &run.maps : nullptr, params.relief_glb, params.compose.canvas_color);
    lane.ms["relief_glb"] = clock.lap_ms();
    if (!params.solid) return lane;
    const SolidMesh solid = relief_solid(run.relief.height, run.relief.aspect, params.solid_params);
    const GlbReport solid_report = write_solid_glb(folder / "relief_solid.glb", solid, params.material);
    lane.solid = {{"vertices", solid.positions.size()},
                  {"triangles", solid.triangles.size()},
                  {"volume_mm3", signed_volume(solid) * 1e9},
                  {"closed", is_closed_manifold(solid)},
                  {"bytes", solid_report.bytes}};
    lane.ms["solid_glb"] = clock.lap_ms();
    return lane;
  });
}

// The relit preview and the turntable frames.
struct Previews {
  glm::vec3 light{0.0f};
  Preview main;
  std::vector<Image<Rgb8>> turntable;
};

Previews render_previews(const ReliefMaps& maps, const GenerateParams& params) {
  Previews previews;
  PreviewParams frame = params.preview;
  frame.light = previews.light = light_from_offset(params.light_offset, maps.aspect);
  previews.main = render_preview(maps, params.material.shading, frame);
  for (const glm::vec3& light : turntable_lights(previews.light, maps.aspect, params.turntable)) {
    frame.light = light;
    previews.turntable.push_back(render_preview(maps, params.material.shading, frame).image);
  }
  return previews;
}

// Writes the maps and previews, one PNG per core at a time; returns their names in writing order.
std::vector<std::string> write_maps(const ReliefMaps& maps, const Previews& previews,
                                    const fs::path& folder) {
  struct PngJob {
    std::string name;
    const Image<Rgb8>* rgb = nullptr;
    const Image<uint16_t>* grey16 = nullptr;
  };
  std::vector<PngJob> pngs = {{"height.png", nullptr, &maps.height},
                              {"normal.png", &maps.normal, nullptr},
                              {"albedo.png", &maps.albedo, nullptr},
                              {"preview.png", &previews.main.image, nullptr}};
  for (size_t k = 0; k < previews.turntable.size(); ++k) {
    char name[48];
    std::snprintf(name, sizeof name, "preview_%03zu.png", k);
    pngs.push_back({name, &previews.turntable[k], nullptr});
  }
  parallel_for(pngs.size(), 0, [&](size_t k) {
    const PngJob& job = pngs[k];
    if (job.grey16) {
      write_png16(folder / job.name, *job.grey16);
    } else {
      write_png(folder / job.name, *job.rgb);
    }
  });
  std::vector<std::string> names;
  for (const PngJob& job : pngs) names.push_back(job.name);
  return names;
}

// report.json's "height": the baked field's mean and maximum, and the composition's form base, the
// strokes above it and their total, relief units.
json height_json(const PipelineResult& run) {
  const ComposeReport& r = run.relief.report;
  return {{"mean", run.maps.report.height_mean},
          {"max", run.maps.report.height_max},
          {"form", {{"max", r.form_max}}},
          {"strokes", {{"mean", r.strokes_mean}, {"max", r.strokes_max}}},
          {"total", {{"max", r.height_max}}}};
}

// report.json's "form": the base's solve and how well the finished relief follows the model.
json form_json(const PipelineResult& run, const GenerateParams& params) {
  if (run.form.height.empty()) return {{"mode", "none"}};
  const FormReport& r = run.form.report;
  return {{"mode", "depth"},
          {"depth", params.form.depth},
          {"max", r.max_height},
          {"covered_pixels", r.covered_pixels},
          {"step_edges", r.step_edges},
          {"clamped_pixels", r.clamped_pixels},
          {"iterations", r.iterations},
          {"solve_factor", r.solve_factor},
          {"residual", r.residual},
          {"converged", r.converged},
          {"balance",
           {{"amount", params.form.balance},
            {"mean_thickness", run.form_balance.mean_thickness},
            {"min_thickness", run.form_balance.min_thickness},
            {"max_thickness", run.form_balance.max_thickness}}},
          {"agreement", run.agreement.gradient_cosine},
          {"rank_correlation", run.agreement.spearman}};
}

// report.json without "files", "timings_ms" and "peak_memory_mib".
json job_report(const fs::path& model_path, const LoadedMesh& loaded, const PipelineResult& run,
                const Previews& previews, const ReliefLaneReport& lane, const GenerateParams& params) {
  json report;
  report["version"] = relievo_version();
  report["model"] = model_path.string();
  report["style"] = std::string(style_name(params.style));
  report["seed"] = params.seed;
  report["load"] = load_report_json(loaded.report);
  json counts = pipeline_counts_json(run);
  counts["model_vertices"] = loaded.report.vertices;
  counts["model_faces"] = loaded.report.faces;
  report["counts"] = counts;
  report["height"] = height_json(run);
  report["form"] = form_json(run, params);
  report["maps"] = {{"width", run.maps.report.width},
                    {"height", run.maps.report.height},
                    {"height_scale", run.maps.height_scale},
                    {"pixel_size", run.maps.cell}};
  report["preview"] = {{"light_position", vec3_json(previews.light)},
                       {"shadowed_pixels", previews.main.report.shadowed_pixels},
                       {"turntable", params.turntable}};
  report["relief_glb"] = {{"nodes", lane.relief_glb.nodes},
                          {"vertices", lane.relief_glb.vertices},
                          {"triangles", lane.relief_glb.triangles},
                          {"form_vertices", lane.relief_glb.form_vertices},
                          {"form_triangles", lane.relief_glb.form_triangles},
                          {"form_error", lane.relief_glb.form_error},
                          {"bytes", lane.relief_glb.bytes}};
  if (!lane.solid.is_null()) report["solid"] = lane.solid;
  if (run.palette.applied) report["palette"] = palette_report_json(params.palette, run.palette);
  report["parameters"] = params_to_json(params);
  return report;
}

}  // namespace

std::string relievo_version() {
  return RELIEVO_VERSION;
}

GenerateResult generate(const fs::path& model_path, const fs::path& folder, const GenerateParams& requested,
                        const GenerateOptions& options) {
  check_params(requested, "parameters");
  GenerateParams params = requested;
  resolve_lengths(&params);
  resolve_palette(&params.palette);  // a bad chart fails here, before any work
  if (folder.empty()) throw UsageError("the output folder must not be empty");
  Progress progress("generate", progress_wanted(options.quiet));
  StageTimer timer([&progress](const std::string& stage) { progress.stage(stage); });
  const LoadedMesh loaded = load_model(model_path, Verbosity{options.quiet}, timer);

  // The input is good once the strokes are made: from then on the products are written into a staging
  // folder, published together at the end (nothing is left of a job that fails on the way).
  std::optional<StagedFolder> staged;
  PipelineResult run;
  std::future<json> model_lane;
  PipelineOptions pipeline{.until = Stage::bake, .release_sampler_scratch = true, .timer = &timer};
  pipeline.after_stage = [&](Stage stage, const PipelineResult& so_far) {
    if (stage != Stage::strokes) return;
    staged.emplace(folder);
    model_lane = start_model_lane(loaded.mesh, so_far, params, staged->path());
  };
  run_pipeline(PipelineInput{loaded.mesh, params}, pipeline, &run);
  if (!staged) throw GeometryError("style " + std::string(style_name(params.style)) + " made no strokes");
  std::future<ReliefLaneReport> relief_lane = start_relief_lane(run, params, staged->path());

  timer.begin("preview");
  const Previews previews = render_previews(run.maps, params);
  timer.begin("write_maps");
  std::vector<std::string> names = write_maps(run.maps, previews, staged->path());
  timer.begin("join");
  const json side_ms = model_lane.get();  // rethrows a side lane's failure
  const ReliefLaneReport lane = relief_lane.get();
  timer.end();
  for (const char* name : {"strokes.png", "outline.png", "relief.glb", "outline.glb"}) names.push_back(name);
  if (params.solid) names.push_back("relief_solid.glb");
  names.push_back("report.json");
  progress.finish();

  GenerateResult result;
  result.report = job_report(model_path, loaded, run, previews, lane, params);
  result.report["files"] = names;
  for (const json& ms : {side_ms, lane.ms})
    for (const auto& [stage, value] : ms.items()) timer.add(stage, value.get<double>());
  if (!run.form.height.empty()) {
    timer.add("form_gradients", run.form.report.gradient_ms);
    timer.add("form_dct", run.form.report.dct_ms);
    timer.add("form_solve", run.form.report.solve_ms);
  }
  result.report["timings_ms"] = timer.json();
  result.report["peak_memory_mib"] = peak_memory_mib();
  write_json(staged->path() / "report.json", result.report);
  staged->publish();
  for (const std::string& name : names) result.files.push_back(staged->final_path(name));
  return result;
}

}  // namespace relievo
