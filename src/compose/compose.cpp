#include "compose/compose.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <string>

#include "canvas/raster.h"
#include "core/error.h"
#include "core/report.h"

namespace relievo {
namespace {

void check_mesh(const StrokeMesh& mesh, size_t index) {
  const size_t n = mesh.positions.size();
  const auto fail = [&](const std::string& why) {
    throw InputError("stroke mesh " + std::to_string(index), why);
  };
  if (mesh.normals.size() != n || mesh.colors.size() != n)
    fail("positions, normals and colours differ in count");
  for (const glm::uvec3& t : mesh.triangles)
    if (t.x >= n || t.y >= n || t.z >= n) fail("triangle index out of range");
  for (const glm::vec3& p : mesh.positions)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) fail("non-finite position");
}

// Twice the signed area of (a, b, c); the edge function of edge a→b at c.
inline float edge(glm::vec2 a, glm::vec2 b, glm::vec2 c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

// Writes one triangle (vertices in height-field pixel coordinates, heights z, colours) into the field at
// the pixel centres it covers (the canvas rasterizer's top-left rule, orthographic: affine weights).
// Keeps the maximum height and the colour of the highest paint.
void rasterize_triangle(const glm::vec2 p[3], const float z[3], const glm::vec3 c[3], Image<float>& depth,
                        Relief* relief) {
  const std::array<ScreenVertex, 3> v = {ScreenVertex{p[0], 0.0f, 1.0f}, ScreenVertex{p[1], 0.0f, 1.0f},
                                         ScreenVertex{p[2], 0.0f, 1.0f}};
  constexpr RasterOptions kOptions{CullMode::none, DepthTest::always, false};
  rasterize_screen_triangle(v, depth, kOptions, [&](const Fragment& f) {
    const glm::vec3 b = f.barycentric;
    const float height = b.x * z[0] + b.y * z[1] + b.z * z[2];
    const size_t k = relief->height.index(f.x, f.y);
    if (relief->painted.pixels[k] && height < relief->height.pixels[k]) return;
    relief->height.pixels[k] = std::max(height, relief->height.pixels[k]);
    relief->color.pixels[k] = b.x * c[0] + b.y * c[1] + b.z * c[2];
    relief->painted.pixels[k] = 1;
  });
}

}  // namespace

std::vector<uint32_t> painters_order(std::span<const StrokeMesh> meshes) {
  std::vector<uint32_t> order(meshes.size());
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) {
    if (meshes[a].weight != meshes[b].weight) return meshes[a].weight > meshes[b].weight;
    if (meshes[a].group != meshes[b].group) return meshes[a].group < meshes[b].group;
    return a < b;
  });
  return order;
}

namespace {

// Lifts vertex v of a mesh (at height-field pixel p) by the field `under` and tilts its normal by the
// field's slope.
void lift_vertex(const Image<float>& under, float cell, glm::vec2 p, glm::vec3* position, glm::vec3* normal) {
  const float base = sample_bilinear(under, p);
  if (!(base > 0.0f)) return;
  position->z += base;
  // For a height-field surface z = f, n ∝ (−∇f, 1); lifting by b gives n' ∝ (n.xy − ∇b · n.z, n.z).
  glm::vec3& n = *normal;
  if (!(n.z > 0.0f)) return;
  const float bx =
      (sample_bilinear(under, p + glm::vec2(1, 0)) - sample_bilinear(under, p - glm::vec2(1, 0))) /
      (2.0f * cell);
  const float by =
      (sample_bilinear(under, p - glm::vec2(0, 1)) - sample_bilinear(under, p + glm::vec2(0, 1))) /
      (2.0f * cell);  // rows go down
  n = glm::normalize(glm::vec3(n.x - bx * n.z, n.y - by * n.z, n.z));
}

// Lifts one mesh onto the field (with pile) or onto the base (without), tilting its normals by the slope
// of what it stands on, and paints it in.
void place(StrokeMesh* mesh, const ComposeParams& params, Image<float>& depth, std::vector<glm::vec2>& pixel,
           Relief* relief) {
  pixel.resize(mesh->positions.size());
  const Image<float>* under = params.pile ? &relief->height : relief->base.empty() ? nullptr : &relief->base;
  for (size_t v = 0; v < mesh->positions.size(); ++v) {
    glm::vec3& position = mesh->positions[v];
    pixel[v] = relief->relief_to_pixel({position.x, position.y});
    if (under) lift_vertex(*under, relief->cell, pixel[v], &position, &mesh->normals[v]);
  }
  for (const glm::uvec3& t : mesh->triangles) {
    const glm::vec2 p[3] = {pixel[t.x], pixel[t.y], pixel[t.z]};
    const float z[3] = {mesh->positions[t.x].z, mesh->positions[t.y].z, mesh->positions[t.z].z};
    const glm::vec3 c[3] = {mesh->colors[t.x], mesh->colors[t.y], mesh->colors[t.z]};
    rasterize_triangle(p, z, c, depth, relief);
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
  if (base) lay_base(*base, &relief);
  relief.order = painters_order(meshes);
  relief.meshes.reserve(meshes.size());
  Image<float> depth(w, h, 1.0f);  // the rasterizer's viewport; no depth test here
  std::vector<glm::vec2> pixel;
  for (uint32_t index : relief.order) {
    relief.meshes.push_back(take(index));
    place(&relief.meshes.back(), params, depth, pixel, &relief);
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
