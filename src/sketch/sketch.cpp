#include "sketch/sketch.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "core/error.h"
#include "core/parallel.h"
#include "core/rng.h"

namespace relievo {

namespace {

// The grade of a pencil name. @throws InputError for a name that is none.
int grade_of(const std::string& pencil) {
  const std::optional<int> grade = pencil_grade(pencil);
  if (!grade) throw InputError("unknown pencil '" + pencil + "' (9H … H, F, HB, B … 8B)");
  return *grade;
}

void check(const SketchInput& input, const SketchParams& p) {
  const Image<float>& l = input.luminance;
  if (l.empty()) throw InputError("a sketch needs a picture of at least one pixel");
  if (!input.detail.empty() && (input.detail.width != l.width || input.detail.height != l.height))
    throw InputError("the detail layer differs in size from the picture");
  if (!input.labels.empty() && (input.labels.width != l.width || input.labels.height != l.height))
    throw InputError("the region labels differ in size from the picture");
  const auto in = [](float v, float lo, float hi) { return v >= lo && v <= hi; };
  if (!in(p.sharpen, 0.0f, 4.0f) || !in(p.sharpen_sigma, 0.5f, 16.0f) || !in(p.density_max, 0.0f, 64.0f) ||
      !in(p.wipe, 0.0f, 1.0f) || !in(p.wipe_radius, 1.0f, 64.0f) || p.detail_grades < 0 ||
      p.detail_grades > 18 || !in(p.light.light, 0.0f, 1.0f) || !in(p.light.shape, 0.0f, 10.0f) ||
      !in(p.light.blend, 0.0f, 1.0f))
    throw InputError("a sketch parameter lies outside its range");
  for (const SketchRegion& r : input.regions) grade_of(r.pencil);
  grade_of(p.defaults.pencil);
}

// The graphite density of a tone level, as a share of the darkest's: the optical density −ln t of the
// level's grey t (mapped onto [0.06, 1], the darkest a soft pencil lays down), so overlaid strokes,
// whose densities add, reach the level's tone.
float level_density(int level) {
  const float darkest = -std::log(0.06f);
  return -std::log(0.06f + 0.94f * level_tone(level)) / darkest;
}

// The pencil, density and pressure of every stroke (§3.1's levels and §3.4's intensity rule).
void assign_inks(const SketchInput& input, const SketchParams& p, SketchResult* out) {
  const size_t n = out->strokes.size();
  out->inks.resize(n);
  out->stroke_levels.resize(n);
  const Image<uint8_t>& levels = out->levels;
  parallel_for(n, 0, [&](size_t k) {
    const SketchStroke& s = out->strokes[k];
    const glm::vec2 centre = 0.5f * (s.points.front() + s.points.back());
    const int x = std::clamp(int(centre.x), 0, levels.width - 1),
              y = std::clamp(int(centre.y), 0, levels.height - 1);
    const glm::vec2 along = s.points.back() - s.points.front();
    const float alpha = std::atan2(std::abs(along.x), std::abs(along.y));  // from the y axis
    const float intensity = stroke_intensity(level_tone(levels(x, y)), alpha, p.light);
    const int level = tone_level(intensity);
    const SketchRegion& region = s.region < 0 ? p.defaults : input.regions[size_t(s.region)];
    const float detail = input.detail.empty() ? 0.0f : input.detail(x, y);
    const float darkness = float(kToneLevels - 1 - level) / float(kToneLevels - 1);
    // A cell drawn with more strokes than the reference count spreads its level's graphite over them.
    const float spread = std::clamp(p.strokes.strokes_per_cell / std::max(s.cell_count, 1.0f), 0.5f, 2.0f);
    StrokeInk& ink = out->inks[k];
    ink.grade = std::max(0, grade_of(region.pencil) - int(std::lround(float(p.detail_grades) * detail)));
    ink.density = p.density_max * level_density(level) * spread;
    ink.pressure = 0.45f + 0.55f * darkness;
    out->stroke_levels[k] = uint8_t(level);
  });
  for (size_t k = 0; k < n; ++k) {
    out->counts.drawn += out->inks[k].density > 0.0f;
    ++out->counts.strokes_per_grade[size_t(out->inks[k].grade)];
  }
}

// Wiping contacts: a jittered grid over the smooth dark parts (tone level < 7, no feature segment in
// the square), where a draughtsman blends the hatching with a stump; edges stay crisp.
std::vector<glm::vec2> wipe_contacts(const SketchResult& s, float radius, uint64_t seed) {
  std::vector<glm::vec2> contacts;
  Rng rng(seed, 0x3a1be);
  const int r = int(std::lround(radius)), step = std::max(2, 2 * r);
  const Image<uint8_t>& dir = s.lines.direction;
  for (int y = r; y < dir.height - r; y += step)
    for (int x = r; x < dir.width - r; x += step) {
      const glm::vec2 c(float(x) + rng.uniform(-0.5f, 0.5f) * float(r),
                        float(y) + rng.uniform(-0.5f, 0.5f) * float(r));
      const int cx = int(c.x), cy = int(c.y);
      if (s.levels.clamped(cx, cy) >= 7) continue;
      bool smooth = true;
      for (int j = -r; j <= r && smooth; ++j)
        for (int i = -r; i <= r && smooth; ++i) smooth = dir.clamped(cx + i, cy + j) == 0;
      if (smooth) contacts.push_back(c);
    }
  return contacts;
}

void begin(StageTimer* timer, const char* stage) {
  if (timer) timer->begin(stage);
}

}  // namespace

SketchResult render_sketch(const SketchInput& input, const SketchParams& params, uint64_t seed,
                           StageTimer* timer) {
  check(input, params);
  SketchResult out;
  begin(timer, "tone");
  out.tone = apply_contrast(sharpen_high_band(input.luminance, params.sharpen, params.sharpen_sigma),
                            params.contrast);
  out.levels = quantize_tone(out.tone);
  begin(timer, "feature_lines");
  out.lines = feature_lines(out.tone, params.lines);
  out.counts.edge_pixels = out.lines.edges;
  out.counts.line_pixels = out.lines.lines;
  begin(timer, "stroke_paths");
  const StrokeField field{out.lines, out.tone, input.labels.empty() ? nullptr : &input.labels,
                          input.detail.empty() ? nullptr : &input.detail};
  out.strokes = stroke_paths(field, input.regions, params.defaults, params.strokes, seed, &out.counts.paths);
  out.counts.strokes = out.strokes.size();
  assign_inks(input, params, &out);
  begin(timer, "paper");
  const Image<float> paper = paper_height(input.luminance.width, input.luminance.height, params.paper, seed);
  begin(timer, "pencil");
  std::vector<std::vector<glm::vec2>> lines(out.strokes.size());
  for (size_t k = 0; k < lines.size(); ++k) lines[k] = out.strokes[k].points;
  Image<float> follow(out.levels.width, out.levels.height);
  for (size_t i = 0; i < follow.pixels.size(); ++i) follow.pixels[i] = level_density(out.levels.pixels[i]);
  Image<float> graphite =
      deposit_strokes(lines, out.inks, paper, params.pencil, seed, &follow, &out.counts.graphite_points);
  if (params.wipe > 0.0f) {
    begin(timer, "wipe");
    const std::vector<glm::vec2> contacts = wipe_contacts(out, params.wipe_radius, seed);
    wipe(&graphite, contacts, params.wipe_radius, params.wipe);
    out.counts.wipes = contacts.size();
  }
  out.picture = paper_picture(graphite, paper);
  if (timer) timer->end();
  return out;
}

Image<Rgb8> direction_image(const FeatureLines& lines) {
  // Eight hues, 45° apart, from direction 1 (red) counter-clockwise.
  static const Rgb8 kHues[8] = {{220, 40, 40},  {220, 150, 30}, {170, 190, 20}, {40, 170, 60},
                                {30, 170, 180}, {40, 90, 220},  {130, 60, 210}, {210, 50, 160}};
  Image<Rgb8> image(lines.direction.width, lines.direction.height, Rgb8(255));
  for (size_t i = 0; i < image.pixels.size(); ++i) {
    const int d = lines.direction.pixels[i];
    if (d == 0) continue;
    const Rgb8 hue = kHues[d - 1];
    const bool edge = lines.kind.pixels[i] == uint8_t(FeatureKind::edge);
    image.pixels[i] = edge ? hue : Rgb8((glm::uvec3(hue) + 255u) / 2u);
  }
  return image;
}

Drawing sketch_drawing(const SketchResult& sketch, const SketchParams& params) {
  Drawing drawing{sketch.picture.width, sketch.picture.height, {}};
  std::vector<int> group_of(size_t(kPencilGrades) * kToneLevels, -1);
  for (size_t k = 0; k < sketch.strokes.size(); ++k) {
    const StrokeInk& ink = sketch.inks[k];
    if (!(ink.density > 0.0f)) continue;
    const size_t key = size_t(ink.grade) * kToneLevels + sketch.stroke_levels[k];
    if (group_of[key] < 0) {
      group_of[key] = int(drawing.groups.size());
      DrawingGroup group;
      group.id = "pencil-" + pencil_name(ink.grade) + "-level-" + std::to_string(sketch.stroke_levels[k]);
      group.opacity =
          std::clamp(0.08f + 0.5f * ink.density / std::max(params.density_max, 1e-6f), 0.05f, 1.0f);
      drawing.groups.push_back(std::move(group));
    }
    const float width = 2.0f * params.pencil.tip * pencil_of(ink.grade).tip;
    StrokePath path{sketch.strokes[k].points, {}};
    for (size_t i = 0; i < path.points.size(); ++i) {
      const float t = float(i) / float(path.points.size() - 1);
      path.widths.push_back(width * (0.4f + 0.6f * std::min({1.0f, 3.0f * t, 2.0f * (1.0f - t) + 0.2f})));
    }
    std::vector<glm::vec2> outline = stroke_outline(path);
    if (outline.size() >= 3)
      drawing.groups[size_t(group_of[key])].polygons.push_back({std::move(outline), Ink::black});
  }
  return drawing;
}

}  // namespace relievo
