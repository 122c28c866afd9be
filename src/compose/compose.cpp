#include "compose/compose.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <string>

#include "canvas/raster.h"
#include "core/error.h"
#include "core/report.h"
#include "relief/bristles.h"

namespace relievo {
namespace {

void check_mesh(const StrokeMesh& mesh, size_t index) {
  const size_t n = mesh.positions.size();
  const auto fail = [&](const std::string& why) {
    throw InputError("stroke mesh " + std::to_string(index), why);
  };
  if (mesh.normals.size() != n || mesh.colors.size() != n)
    fail("positions, normals and colours differ in count");
  if (!mesh.footprint_of.empty() && mesh.footprint_of.size() != n) fail("footprint_of differs in count");
  for (const uint8_t f : mesh.footprint_of)
    if (f >= mesh.footprints.size()) fail("footprint index out of range");
  for (const glm::uvec3& t : mesh.triangles)
    if (t.x >= n || t.y >= n || t.z >= n) fail("triangle index out of range");
  for (const glm::vec3& p : mesh.positions)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) fail("non-finite position");
}

// Twice the signed area of (a, b, c); the edge function of edge a→b at c.
inline float edge(glm::vec2 a, glm::vec2 b, glm::vec2 c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

// One triangle to rasterize: vertices in height-field pixel coordinates, heights above the canvas (z),
// the mesh's own heights above the paint beneath (own), colours, and the footprints under its corners.
struct TriangleInput {
  glm::vec2 p[3];
  float z[3], own[3];
  glm::vec3 c[3];
  const StrokeMesh* mesh = nullptr;  // footprints and marks; null = no marks
  uint8_t footprint[3] = {0, 0, 0};
  float crest = 0.0f;
  bool replace = false;  // the paint is laid over what is there (true) or kept where the field is higher
};

// The footprints under relief point xy among the triangle's corners' footprints: the nearest, and the
// share of the runner-up where the two meet (0 away from the seam, ½ on it), so marks blend across the
// seam between two strokes instead of stepping.
struct FootprintBlend {
  const Footprint* nearest = nullptr;
  const Footprint* other = nullptr;
  float share = 0.0f;
};

FootprintBlend footprints_at(const TriangleInput& t, glm::vec2 xy, float seam) {
  const auto& f = t.mesh->footprints;
  FootprintBlend blend{&f[t.footprint[0]], nullptr, 0.0f};
  if (t.footprint[0] == t.footprint[1] && t.footprint[1] == t.footprint[2]) return blend;
  float d[3];
  for (int k = 0; k < 3; ++k) d[k] = footprint_distance(f[t.footprint[k]], xy, FootprintShape::capsule);
  int best = 0;
  for (int k = 1; k < 3; ++k)
    if (d[k] < d[best]) best = k;
  int second = -1;
  for (int k = 0; k < 3; ++k)
    if (t.footprint[k] != t.footprint[best] && (second < 0 || d[k] < d[second])) second = k;
  blend.nearest = &f[t.footprint[best]];
  const float gap = d[second] - d[best];
  if (gap < seam) {
    blend.other = &f[t.footprint[second]];
    blend.share = 0.5f * (1.0f - gap / seam);
  }
  return blend;
}

// Writes one triangle into the field at the pixel centres it covers (the canvas rasterizer's top-left
// rule, orthographic: affine weights), with its mesh's brush marks. Keeps the maximum height and the
// colour of the highest paint.
void rasterize_triangle(const TriangleInput& t, Image<float>& depth, Relief* relief) {
  const std::array<ScreenVertex, 3> v = {ScreenVertex{t.p[0], 0.0f, 1.0f}, ScreenVertex{t.p[1], 0.0f, 1.0f},
                                         ScreenVertex{t.p[2], 0.0f, 1.0f}};
  constexpr RasterOptions kOptions{CullMode::none, DepthTest::always, false};
  rasterize_screen_triangle(v, depth, kOptions, [&](const Fragment& f) {
    const glm::vec3 b = f.barycentric;
    float height = b.x * t.z[0] + b.y * t.z[1] + b.z * t.z[2];
    float scale = 1.0f;
    glm::vec2 tangent(0.0f);
    if (t.mesh) {
      const glm::vec2 xy = relief->pixel_to_relief({float(f.x) + 0.5f, float(f.y) + 0.5f});
      const float own = b.x * t.own[0] + b.y * t.own[1] + b.z * t.own[2];
      const FootprintBlend under = footprints_at(t, xy, 6.0f * relief->cell);
      BrushSample mark = brush_sample(t.mesh->marks, *under.nearest, xy, own, t.crest, relief->cell);
      if (under.other) {
        const BrushSample next = brush_sample(t.mesh->marks, *under.other, xy, own, t.crest, relief->cell);
        mark.height += under.share * (next.height - mark.height);
        mark.color_scale += under.share * (next.color_scale - mark.color_scale);
      }
      height += mark.height - own;
      scale = mark.color_scale;
      tangent = {mark.tangent.x, -mark.tangent.y};
    }
    const size_t k = relief->height.index(f.x, f.y);
    if (!t.replace && relief->painted.pixels[k] && height < relief->height.pixels[k]) return;
    relief->height.pixels[k] = t.replace ? height : std::max(height, relief->height.pixels[k]);
    relief->color.pixels[k] = glm::clamp(scale * (b.x * t.c[0] + b.y * t.c[1] + b.z * t.c[2]), 0.0f, 1.0f);
    relief->direction.pixels[k] = tangent;
    relief->painted.pixels[k] = 1;
  });
}

}  // namespace

std::vector<uint32_t> painters_order(std::span<const StrokeMesh> meshes) {
  std::vector<uint32_t> order(meshes.size());
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) {
    if (meshes[a].layer != meshes[b].layer) return meshes[a].layer < meshes[b].layer;
    if (meshes[a].weight != meshes[b].weight) return meshes[a].weight > meshes[b].weight;
    if (meshes[a].group != meshes[b].group) return meshes[a].group < meshes[b].group;
    return a < b;
  });
  return order;
}

namespace {

// What a stroke stands on: the field (base and paint, with pile) or the base alone, sampled over a disc
// of `radius` pixels (0 = bilinear at the point).
struct Support {
  const Image<float>* field = nullptr;  // never null
  const Image<float>* base = nullptr;   // null: the bare canvas at 0
  float radius = 0.0f;
};

// A height and its slope, per pixel (x right, y up).
struct Slope {
  float height = 0.0f;
  glm::vec2 gradient{0.0f};
};

// `image` about pixel p: with radius 0 the bilinear value and the central differences one pixel either
// way; else the mean of the centre and a ring of six at two thirds of the radius, and the ring's
// least-squares slope (Σ f_k u_k / (3 ρ) for six unit directions u_k at radius ρ).
Slope sample_slope(const Image<float>& image, glm::vec2 p, float radius) {
  Slope s;
  if (!(radius > 0.0f)) {
    s.height = sample_bilinear(image, p);
    s.gradient = {sample_bilinear(image, p + glm::vec2(1, 0)) - sample_bilinear(image, p - glm::vec2(1, 0)),
                  sample_bilinear(image, p - glm::vec2(0, 1)) - sample_bilinear(image, p + glm::vec2(0, 1))};
    s.gradient *= 0.5f;  // rows go down
    return s;
  }
  constexpr float kRing[6][2] = {{1.0f, 0.0f},  {0.5f, 0.8660254f},   {-0.5f, 0.8660254f},
                                 {-1.0f, 0.0f}, {-0.5f, -0.8660254f}, {0.5f, -0.8660254f}};
  const float ring = radius * (2.0f / 3.0f);
  float sum = sample_bilinear(image, p);
  for (const auto& u : kRing) {
    const float f = sample_bilinear(image, p + ring * glm::vec2(u[0], u[1]));
    sum += f;
    s.gradient += f * glm::vec2(u[0], -u[1]);  // rows go down
  }
  s.height = sum / 7.0f;
  s.gradient /= 3.0f * ring;
  return s;
}

// The support at p counting `share` of the paint above the base.
Slope support_slope(const Support& s, glm::vec2 p, float share) {
  const Slope field = sample_slope(*s.field, p, s.radius);
  if (share >= 1.0f || s.field == s.base) return field;
  const Slope base = s.base ? sample_slope(*s.base, p, s.radius) : Slope{};
  return {base.height + share * (field.height - base.height),
          base.gradient + share * (field.gradient - base.gradient)};
}

// Lifts a vertex (at height-field pixel p) by its support (`share` of the paint) and tilts its normal by
// that support's slope.
void lift_vertex(const Support& support, float share, float cell, glm::vec2 p, glm::vec3* position,
                 glm::vec3* normal) {
  const Slope under = support_slope(support, p, share);
  if (!(under.height > 0.0f)) return;
  position->z += under.height;
  // For a height-field surface z = f, n ∝ (−∇f, 1); lifting by b gives n' ∝ (n.xy − ∇b · n.z, n.z).
  glm::vec3& n = *normal;
  if (!(n.z > 0.0f)) return;
  const glm::vec2 gradient = under.gradient / cell;
  n = glm::normalize(glm::vec3(n.x - gradient.x * n.z, n.y - gradient.y * n.z, n.z));
}

// Lifts one mesh onto the field (with pile) or onto the base (without), tilting its normals by the slope
// of what it stands on, and paints it in.
void place(StrokeMesh* mesh, const ComposeParams& params, Image<float>& depth, std::vector<glm::vec2>& pixel,
           std::vector<float>& own, Relief* relief) {
  pixel.resize(mesh->positions.size());
  own.resize(mesh->positions.size());
  float crest = 0.0f;
  for (const glm::vec3& position : mesh->positions) crest = std::max(crest, position.z);
  const Image<float>* base = relief->base.empty() ? nullptr : &relief->base;
  const Support support{params.pile ? &relief->height : base, base, params.lift_radius / relief->cell};
  // With a pile share below 1 the stroke sinks into the wet paint beneath by its own thickness: it rests
  // on that share of the paint at its crest and on all of it at its edge, so it meets the paint round it
  // without a step.
  const float sink = params.pile ? 1.0f - params.pile_share : 0.0f;
  for (size_t v = 0; v < mesh->positions.size(); ++v) {
    glm::vec3& position = mesh->positions[v];
    own[v] = position.z;
    pixel[v] = relief->relief_to_pixel({position.x, position.y});
    const float share = crest > 0.0f ? 1.0f - sink * std::clamp(position.z / crest, 0.0f, 1.0f) : 1.0f;
    if (support.field) lift_vertex(support, share, relief->cell, pixel[v], &position, &mesh->normals[v]);
  }
  const bool marked = !mesh->footprint_of.empty();
  TriangleInput input;
  input.mesh = marked ? mesh : nullptr;
  input.crest = crest;
  input.replace = params.pile && params.pile_share < 1.0f;
  for (const glm::uvec3& t : mesh->triangles) {
    for (int k = 0; k < 3; ++k) {
      const uint32_t v = t[k];
      input.p[k] = pixel[v];
      input.z[k] = mesh->positions[v].z;
      input.own[k] = own[v];
      input.c[k] = mesh->colors[v];
      if (marked) input.footprint[k] = mesh->footprint_of[v];
    }
    rasterize_triangle(input, depth, relief);
  }
  relief->report.vertices += mesh->positions.size();
  relief->report.triangles += mesh->triangles.size();
}

// compose() for either copied or moved meshes: take(index) yields the mesh to place.
// The base sampled at the field's pixel centres (a copy when the sizes match); the field starts as it.
void lay_base(const Image<float>& base, Relief* relief) {
  for (float b : base.pixels)
    if (!std::isfinite(b) || b < 0.0f)
      throw InputError("compose", "form base heights must be finite and >= 0");
  if (base.width == relief->height.width && base.height == relief->height.height) {
    relief->base = base;
  } else {
    relief->base = Image<float>(relief->height.width, relief->height.height);
    const float scale = float(base.width);  // base pixels per relief unit
    for (int j = 0; j < relief->base.height; ++j)
      for (int i = 0; i < relief->base.width; ++i) {
        const glm::vec2 xy = relief->pixel_to_relief({float(i) + 0.5f, float(j) + 0.5f});
        relief->base(i, j) = sample_bilinear(base, glm::vec2(xy.x, relief->aspect - xy.y) * scale);
      }
  }
  relief->height = relief->base;
}

// The report's height statistics: of the whole field, of the base, and of the paint above the base.
void height_statistics(Relief* relief) {
  ComposeReport& report = relief->report;
  double sum = 0.0, strokes_sum = 0.0;
  const bool has_base = !relief->base.empty();
  for (size_t k = 0; k < relief->height.pixels.size(); ++k) {
    const float height = relief->height.pixels[k], base = has_base ? relief->base.pixels[k] : 0.0f;
    report.height_max = std::max(report.height_max, height);
    report.form_max = std::max(report.form_max, base);
    if (!relief->painted.pixels[k]) continue;
    ++report.painted_pixels;
    sum += height;
    strokes_sum += height - base;
    report.strokes_max = std::max(report.strokes_max, height - base);
  }
  const double n = double(std::max<size_t>(report.painted_pixels, 1));
  report.height_mean = float(sum / n);
  report.strokes_mean = float(strokes_sum / n);
}

template <class Take>
Relief compose_with(std::span<const StrokeMesh> meshes, CanvasSize canvas, const ComposeParams& params,
                    const Image<float>* base, Take&& take) {
  Stopwatch clock;
  if (canvas.width <= 0 || canvas.height <= 0)
    throw InputError("compose", "empty canvas (" + std::to_string(canvas.width) + "x" +
                                    std::to_string(canvas.height) + ")");
  if (params.resolution < 0) throw InputError("compose", "negative height-field resolution");
  if (!(params.lift_radius >= 0.0f) || !std::isfinite(params.lift_radius))
    throw InputError("compose", "lift_radius must be finite and >= 0");
  if (!(params.pile_share >= 0.0f && params.pile_share <= 1.0f))
    throw InputError("compose", "pile_share must be in [0, 1]");
  if (base && base->empty()) throw InputError("compose", "empty form base");
  for (size_t m = 0; m < meshes.size(); ++m) check_mesh(meshes[m], m);

  Relief relief;
  const int w = params.resolution > 0 ? params.resolution : canvas.width;
  relief.aspect = float(canvas.height) / float(canvas.width);
  const int h = std::max(1, int(std::lround(double(w) * double(canvas.height) / double(canvas.width))));
  relief.cell = 1.0f / float(w);
  relief.height = Image<float>(w, h, 0.0f);
  relief.color = Image<glm::vec3>(w, h, params.canvas_color);
  relief.painted = Image<uint8_t>(w, h, 0);
  relief.direction = Image<glm::vec2>(w, h, glm::vec2(0.0f));
  if (base) lay_base(*base, &relief);
  relief.order = painters_order(meshes);
  relief.meshes.reserve(meshes.size());
  Image<float> depth(w, h, 1.0f);  // the rasterizer's viewport; no depth test here
  std::vector<glm::vec2> pixel;
  std::vector<float> own;
  for (uint32_t index : relief.order) {
    relief.meshes.push_back(take(index));
    place(&relief.meshes.back(), params, depth, pixel, own, &relief);
  }

  height_statistics(&relief);
  relief.report.meshes = relief.meshes.size();
  relief.report.ms = clock.elapsed_ms();
  return relief;
}

}  // namespace

Relief compose(std::span<const StrokeMesh> meshes, CanvasSize canvas, const ComposeParams& params,
               const Image<float>* base) {
  return compose_with(meshes, canvas, params, base, [&](uint32_t index) { return meshes[index]; });
}

Relief compose(std::vector<StrokeMesh>&& meshes, CanvasSize canvas, const ComposeParams& params,
               const Image<float>* base) {
  std::vector<StrokeMesh> input = std::move(meshes);
  return compose_with(input, canvas, params, base, [&](uint32_t index) { return std::move(input[index]); });
}

float surface_height(const StrokeMesh& mesh, glm::vec2 xy) {
  float best = -1.0f;
  for (const glm::uvec3& t : mesh.triangles) {
    const glm::vec3 &a = mesh.positions[t.x], &b = mesh.positions[t.y], &c = mesh.positions[t.z];
    const glm::vec2 a2(a), b2(b), c2(c);
    const float area = edge(a2, b2, c2);
    if (!(std::abs(area) > 0.0f)) continue;
    const float w0 = edge(b2, c2, xy) / area, w1 = edge(c2, a2, xy) / area, w2 = edge(a2, b2, xy) / area;
    constexpr float kSlack = -1e-6f;
    if (w0 < kSlack || w1 < kSlack || w2 < kSlack) continue;
    best = std::max(best, w0 * a.z + w1 * b.z + w2 * c.z);
  }
  return best;
}

}  // namespace relievo
