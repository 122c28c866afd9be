#include "penink/penink.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/parallel.h"
#include "core/rng.h"
#include "penink/passes.h"

namespace relievo {

namespace {

const char* const kLayers[] = {"texture", "filler", "shadow", "outline"};

// What every pass reads.
struct Scene {
  const Mesh& mesh;
  const Canvas& canvas;
  const Camera& camera;
  const SurfaceDomain& domain;
  const PeninkParams& params;
  const PeninkPlugins& plugins;
  const Image<float>& tone;
  const std::vector<FaceFrame>& frames;
  PixelProjection projection;
  uint64_t seed;
};

// The darkest tone a pass must reach on the visible surface.
float pass_tone_max(const Scene& scene, const HatchPass& pass) {
  float darkest = 0.0f;
  for (int y = 0; y < scene.canvas.height; ++y)
    for (int x = 0; x < scene.canvas.width; ++x) {
      if (!scene.canvas.covered(x, y)) continue;
      if (pass.shadow && (*scene.plugins.shadow)(x, y) == 0) continue;
      darkest = std::max(darkest, pass_tone(pass, scene.params, scene.tone(x, y)));
    }
  return darkest;
}

// The plank gap lines of a chart: `planks` boards across its visible range (level −1).
std::vector<HatchLine> plank_gaps(const StretchTable& table, uint32_t chart, int planks) {
  std::vector<HatchLine> gaps;
  const float width = (table.s_max() - table.s_min) / float(planks);
  for (int k = 1; k < planks; ++k) {
    const float s = table.s_min + float(k) * width;
    gaps.push_back({chart, s, -1, table.at(s)});
  }
  return gaps;
}

struct PassContext {
  const Scene& scene;
  const HatchPass& pass;
  float tone_max;
  std::vector<StretchTable> tables;
};

// The thickness samples of one traced path of `line`.
std::vector<InkSample> path_samples(const PassContext& pc, const HatchLine& line, const SurfacePath& path,
                                    float threshold) {
  const Scene& s = pc.scene;
  const PeninkParams& params = s.params;
  const StretchTable& table = pc.tables[line.chart];
  const glm::vec2 normal = pc.pass.normals[line.chart];
  // Planks: each board a little lighter or darker, the gap strokes' share of the tone left to the grain.
  const float board_width = (table.s_max() - table.s_min) / float(std::max(1, params.planks));
  const float gap = params.plank_gap * params.thickness_max;
  float board = 1.0f;
  if (pc.pass.grain) {
    Rng board_rng(s.seed, 0x9000000ull + uint64_t(std::max(0.0f, (line.offset - table.s_min) / board_width)));
    board = 0.8f + 0.4f * board_rng.uniform();
  }
  std::vector<InkSample> samples;
  for (const PathVertex& v : path.vertices) {
    // Traced vertices passed the visibility tests, so they lie on the canvas.
    const int x = std::clamp(int(v.pixel.x), 0, s.canvas.width - 1), y = std::clamp(int(v.pixel.y), 0, s.canvas.height - 1);
    const float rho = stretching_factor(image_jacobian(s.projection, v.position, s.frames[v.face]), normal);
    const float ratio = line.rho_bar > 0.0f ? rho / line.rho_bar : 1.0f;
    float tone = pass_tone(pc.pass, params, v.tone);
    if (pc.pass.grain) tone = std::max(0.0f, board * tone - (rho > 0.0f ? gap / (rho * board_width) : 0.0f));
    float thickness = 0.0f;
    if (line.level < 0)
      thickness = v.tone > 0.02f ? gap : 0.0f;
    else
      thickness = hatch_thickness(line.level, tone, pc.tone_max, ratio, params.layout.spreading, pc.pass.thickness_max);
    if (pc.pass.indicated && std::clamp(s.canvas.detail(x, y) / params.indication_full, 0.0f, 1.0f) <= threshold)
      thickness = 0.0f;
    if (pc.pass.shadow && (*s.plugins.shadow)(x, y) == 0) thickness = 0.0f;
    samples.push_back({v.pixel, thickness});
  }
  return samples;
}

// Lays out, traces and samples the strokes of one pass.
std::vector<TracedStroke> trace_pass(const Scene& s, const HatchPass& pass, size_t index, PeninkReport* report) {
  PassContext pc{s, pass, pass_tone_max(s, pass), {}};
  report->tone_max.push_back(pc.tone_max);
  if (!(pc.tone_max > 1e-3f)) {
    report->spacing.push_back(0.0f);
    return {};
  }
  LayoutParams layout = s.params.layout;
  layout.spacing = pass.thickness_max / pc.tone_max;
  report->spacing.push_back(layout.spacing);
  pc.tables = stretch_tables(s.canvas, s.mesh, s.domain, s.frames, s.projection, pass.normals);
  std::vector<HatchLine> lines;
  for (uint32_t c = 0; c < s.domain.chart_count; ++c) {
    if (pass.grain)
      for (const HatchLine& gap : plank_gaps(pc.tables[c], c, std::max(1, s.params.planks))) lines.push_back(gap);
    for (const HatchLine& line : layout_lines(pc.tables[c], c, layout)) lines.push_back(line);
  }
  report->lines += lines.size();
  const LineTracer tracer(s.mesh, s.domain, s.canvas, s.camera, s.tone, pass.normals, s.params.trace);
  std::vector<std::vector<TracedStroke>> per_line(lines.size());
  parallel_for(lines.size(), 0, [&](size_t i) {
    Rng rng(s.seed, (uint64_t(index) << 40) + i);
    const float threshold = 1e-6f + (1.0f - 1e-6f) * rng.uniform();
    for (const SurfacePath& path : tracer.trace(lines[i].chart, lines[i].offset)) {
      TracedStroke stroke{lines[i], index, path_samples(pc, lines[i], path, threshold),
                          s.mesh.object_of(path.vertices.front().face)};
      per_line[i].push_back(std::move(stroke));
    }
  });
  std::vector<TracedStroke> traced;
  for (std::vector<TracedStroke>& strokes : per_line)
    for (TracedStroke& stroke : strokes) {
      report->path_vertices += stroke.samples.size();
      traced.push_back(std::move(stroke));
    }
  report->paths += traced.size();
  return traced;
}

}  // namespace

namespace {

// The groups of the drawing: per object, the four layers in painting order.
struct Layers {
  std::vector<DrawingGroup> groups;
  size_t index(uint32_t object, int layer) const { return size_t(object) * 4 + size_t(layer); }
};

void add_strokes(const std::vector<StrokePath>& strokes, int layer, uint32_t object, Layers* layers,
                 PeninkResult* result) {
  LayerCounts& counts = result->report.layers[kLayers[layer]];
  DrawingGroup& group = layers->groups[layers->index(object, layer)];
  for (const StrokePath& stroke : strokes) {
    std::vector<glm::vec2> outline = stroke_outline(stroke);
    if (outline.size() < 3) continue;
    group.polygons.push_back({std::move(outline), Ink::black});
    ++counts.strokes;
    ++counts.polygons;
    result->plotter_strokes.push_back(stroke);
  }
  counts.ink_length += ink_length(strokes);
}

// Turns one traced stroke into ink in its layer.
void ink_stroke(const TracedStroke& traced, const HatchPass& pass, const PeninkParams& params, uint64_t seed,
                size_t serial, Layers* layers, PeninkResult* result) {
  Rng rng(seed, 0xA000000000ull + serial);
  const int layer = pass.shadow ? 2 : (traced.line.level > 0 ? 1 : 0);
  if (pass.stipple) {
    LayerCounts& counts = result->report.layers[kLayers[layer]];
    DrawingGroup& group = layers->groups[layers->index(traced.object, layer)];
    for (InkPolygon& dot : stipples(traced.samples, params.stipple, rng)) {
      glm::vec2 centre(0.0f);
      for (glm::vec2 p : dot.points) centre += p / float(dot.points.size());
      const float radius = glm::length(dot.points[0] - centre);
      result->plotter_strokes.push_back({{centre - glm::vec2(0.5f * radius, 0.0f), centre + glm::vec2(0.5f * radius, 0.0f)},
                                         {2.0f * radius, 2.0f * radius}});
      group.polygons.push_back(std::move(dot));
      ++counts.strokes;
      ++counts.polygons;
    }
    return;
  }
  InkStyle style = params.ink;
  if (pass.grain && traced.line.level >= 0) style.waviness *= 2.5f;
  std::vector<StrokePath> strokes = ink_strokes(traced.samples, style, rng);
  if (pass.grain && traced.line.level >= 0) strokes = broken_strokes(strokes, 25.0f, 120.0f, 3.0f, 12.0f, rng);
  if (pass.grain && traced.line.level < 0) strokes = broken_strokes(strokes, 60.0f, 240.0f, 1.0f, 4.0f, rng);
  add_strokes(strokes, layer, traced.object, layers, result);
}

void check_inputs(const Mesh& mesh, const Canvas& canvas, const SurfaceDomain& domain, const PeninkPlugins& plugins) {
  if (canvas.face.empty() || canvas.barycentric.empty())
    throw InputError("the canvas has no surface layers (render it with surface_layers)");
  if (domain.corner_uv.size() != mesh.triangles.size() || domain.face_chart.size() != mesh.triangles.size())
    throw InputError("the surface domain has " + std::to_string(domain.corner_uv.size()) + " faces for " +
                     std::to_string(mesh.triangles.size()) + " triangles");
  for (uint32_t c : domain.face_chart)
    if (c >= domain.chart_count) throw InputError("a face's chart lies outside the domain's charts");
  if (plugins.shadow && (plugins.shadow->width != canvas.width || plugins.shadow->height != canvas.height))
    throw InputError("the shadow mask is not the canvas's size");
}

}  // namespace

void validate(const PeninkParams& p) {
  const auto in = [](float x, float lo, float hi, const char* name) {
    check_range(x, lo, hi, std::string("penink.") + name);
  };
  in(p.thickness_max, 0.05f, 64.0f, "thickness_max");
  in(p.layout.spreading, 1.0f, 8.0f, "spreading");
  in(p.layout.step_fraction, 1e-4f, 0.5f, "step_fraction");
  in(p.ink.thickness_min, 0.0f, p.thickness_max, "thickness_min");
  in(p.ink.dash_period, 0.5f, 1000.0f, "dash_period");
  in(p.ink.thickness_jitter, 0.0f, 1.0f, "thickness_jitter");
  in(p.ink.waviness, 0.0f, 100.0f, "waviness");
  in(p.ink.wave_length, 1.0f, 10000.0f, "wave_length");
  in(p.crosshatch_from, 0.0f, 0.99f, "crosshatch_from");
  in(p.indication_full, 1e-3f, 1.0f, "indication_full");
  in(float(p.planks), 1.0f, 1000.0f, "planks");
  in(p.plank_gap, 0.0f, 10.0f, "plank_gap");
  in(p.shadow_tone, 0.0f, 1.0f, "shadow_tone");
  in(p.stipple.diameter, 0.1f, 64.0f, "stipple.diameter");
  if (p.tone.constant) in(*p.tone.constant, 0.0f, 1.0f, "tone.constant");
}

PeninkResult render_penink(const Mesh& mesh, const CanvasResult& canvas_result, const SurfaceDomain& domain,
                           const PeninkParams& params, const PeninkPlugins& plugins, uint64_t seed,
                           StageTimer* timer) {
  validate(params);
  const Canvas& canvas = canvas_result.canvas;
  check_inputs(mesh, canvas, domain, plugins);
  const auto stage = [timer](const char* name) {
    if (timer) timer->begin(name);
  };
  stage("tone");
  const Image<float> tone = target_tone(canvas, canvas_result.camera, params.tone);
  const std::vector<FaceFrame> frames = face_frames(mesh, domain);
  Scene scene{mesh, canvas, canvas_result.camera, domain, params, plugins, tone, frames,
              PixelProjection(canvas_result.camera), seed};
  const std::vector<glm::vec2> along =
      stroke_directions(params.directions, canvas, mesh, domain, frames, scene.projection);
  const std::vector<HatchPass> passes = hatch_passes(params, along, plugins.shadow != nullptr);

  PeninkResult result;
  for (const char* layer : kLayers) result.report.layers[layer] = LayerCounts{};
  stage("hatching");
  for (size_t i = 0; i < passes.size(); ++i)
    for (TracedStroke& stroke : trace_pass(scene, passes[i], i, &result.report))
      result.traced.push_back(std::move(stroke));

  stage("ink");
  const uint32_t objects = std::max(mesh.object_count(), uint32_t(plugins.outlines.size()));
  Layers layers;
  for (uint32_t o = 0; o < objects; ++o)
    for (const char* layer : kLayers) layers.groups.push_back({"object-" + std::to_string(o) + "-" + layer, {}});
  for (size_t k = 0; k < result.traced.size(); ++k)
    ink_stroke(result.traced[k], passes[result.traced[k].pass], params, seed, k, &layers, &result);
  for (uint32_t o = 0; o < plugins.outlines.size(); ++o) add_strokes(plugins.outlines[o], 3, o, &layers, &result);
  result.drawing.width = canvas.width;
  result.drawing.height = canvas.height;
  result.drawing.groups = std::move(layers.groups);
  if (timer) timer->end();
  return result;
}

}  // namespace relievo
