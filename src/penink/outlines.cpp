#include "penink/outlines.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/error.h"
#include "core/parallel.h"
#include "penink/creases.h"
#include "penink/depth_raster.h"
#include "penink/outline_paths.h"
#include "penink/planar_edges.h"

namespace relievo {

namespace {

void check_param(float value, float lo, float hi, const char* name) {
  check_range(value, lo, hi, std::string("outline parameter ") + name);
}

void validate(const Canvas& canvas, const Camera& camera, const InkOutlineParams& p, const Image<float>* tone) {
  if (canvas.width != camera.width || canvas.height != camera.height ||
      canvas.object_id.width != canvas.width || canvas.depth.width != canvas.width ||
      canvas.shade.width != canvas.width)
    throw InputError("outlines: the canvas (" + std::to_string(canvas.width) + "x" +
                     std::to_string(canvas.height) + ") does not match its camera (" +
                     std::to_string(camera.width) + "x" + std::to_string(camera.height) + ") or its layers");
  if (tone && (tone->width != canvas.width || tone->height != canvas.height))
    throw InputError("outlines: the tone image is " + std::to_string(tone->width) + "x" +
                     std::to_string(tone->height) + ", the canvas " + std::to_string(canvas.width) + "x" +
                     std::to_string(canvas.height));
  for (const InkOutlineTypeParams& t : p.types) check_param(t.width, 0.0f, 0.1f, "width");
  check_param(p.tone_weight, 0.0f, 1.0f, "tone_weight");
  check_param(p.contrast_weight, 0.0f, 1.0f, "contrast_weight");
  check_param(p.tone_full, 1e-3f, 1.0f, "tone_full");
  check_param(p.contrast_full, 1e-3f, 1.0f, "contrast_full");
  check_param(p.crease_degrees, 0.0f, 180.0f, "crease_degrees");
  check_param(p.crease_depth_tolerance, 0.0f, 1.0f, "crease_depth_tolerance");
  check_param(p.crease_min_length, 0.0f, 1.0f, "crease_min_length");
  check_param(p.depth_jump, 0.0f, 100.0f, "depth_jump");
  check_param(p.slope_allowance, 0.0f, 1000.0f, "slope_allowance");
  check_param(p.smoothing, 0.0f, 100.0f, "smoothing");
  check_param(p.simplify, 0.0f, 100.0f, "simplify");
  check_param(p.min_length, 0.0f, 1e6f, "min_length");
  check_param(p.min_width, 0.0f, 1e3f, "min_width");
}

// Darkness per pixel: the given tone, or 1 - shade on covered pixels; the background is white paper.
Image<float> darkness_image(const Canvas& canvas, const Image<float>* tone) {
  if (tone) return *tone;
  Image<float> dark(canvas.width, canvas.height, 0.0f);
  for (size_t i = 0; i < dark.pixels.size(); ++i)
    if (canvas.object_id.pixels[i] != kBackground)
      dark.pixels[i] = std::clamp(1.0f - canvas.shade.pixels[i].x, 0.0f, 1.0f);
  return dark;
}

// 1 where the two-sided canvas shows a back face of the mesh: the nearest back face lies in front of the
// nearest front face (as the canvas's own depth test decided; comparing with the canvas depth instead
// would take the back faces meeting a silhouette edge for the front face they touch there).
Image<uint8_t> back_facing(const Canvas& canvas, const Camera& camera, const Mesh& mesh) {
  const glm::mat4 view = camera.view(), projection = camera.projection();
  const Image<float> back =
      render_view_depth(mesh, view, projection, canvas.width, canvas.height, CullMode::front);
  const Image<float> front =
      render_view_depth(mesh, view, projection, canvas.width, canvas.height, CullMode::back);
  Image<uint8_t> result(canvas.width, canvas.height, 0);
  for (size_t i = 0; i < result.pixels.size(); ++i)
    result.pixels[i] = canvas.object_id.pixels[i] != kBackground && back.pixels[i] < front.pixels[i];
  return result;
}

constexpr uint8_t kCreaseType = uint8_t(EdgeType::crease);

// `mark` grown by `radius` pixels (a square).
Image<uint8_t> grown(const Image<uint8_t>& mark, int radius) {
  const int w = mark.width, h = mark.height;
  Image<uint8_t> result(w, h, 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (mark(x, y))
        for (int v = std::max(y - radius, 0); v <= std::min(y + radius, h - 1); ++v)
          for (int u = std::max(x - radius, 0); u <= std::min(x + radius, w - 1); ++u) result(u, v) = 1;
  return result;
}

// The pixels within a pixel of an o1–o3 edge: mesh creases there run along an outline already.
Image<uint8_t> near_outlines(const PlanarEdges& edges, int w, int h) {
  Image<uint8_t> mark(w, h, 0);
  for (int y = 1; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (edges.horizontal(x, y) && edges.horizontal(x, y) != kCreaseType) mark(x, y - 1) = mark(x, y) = 1;
  for (int y = 0; y < h; ++y)
    for (int x = 1; x < w; ++x)
      if (edges.vertical(x, y) && edges.vertical(x, y) != kCreaseType) mark(x - 1, y) = mark(x, y) = 1;
  return grown(mark, 1);
}

// The pixel-boundary creases away from the projected mesh creases (which draw those exactly): where
// parts of the mesh meet or cross, and creases the mesh shades but does not share an edge along.
PlanarEdges shading_creases(const PlanarEdges& edges, const std::vector<CreaseTrace>& traces, int w, int h) {
  Image<uint8_t> mark(w, h, 0);
  for (const CreaseTrace& t : traces)
    for (const glm::vec2& p : t.points)
      if (mark.contains(int(std::floor(p.x)), int(std::floor(p.y))))
        mark(int(std::floor(p.x)), int(std::floor(p.y))) = 1;
  const Image<uint8_t> traced = grown(mark, 2);
  PlanarEdges result;
  result.horizontal.reset(w, h + 1, 0);
  result.vertical.reset(w + 1, h, 0);
  for (int y = 1; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (edges.horizontal(x, y) == kCreaseType && !traced(x, y - 1) && !traced(x, y))
        result.horizontal(x, y) = kCreaseType;
  for (int y = 0; y < h; ++y)
    for (int x = 1; x < w; ++x)
      if (edges.vertical(x, y) == kCreaseType && !traced(x - 1, y) && !traced(x, y))
        result.vertical(x, y) = kCreaseType;
  return result;
}

// The raw outline of a pixel chain: the midpoints of its unit edges (open chains keep their end corners),
// each with the darkness of the nearer side and the darkness difference across it.
OutlinePolyline chain_polyline(const PixelChain& chain, const Canvas& canvas, const Image<float>& dark) {
  OutlinePolyline line;
  line.closed = chain.closed;
  const size_t edges = chain.corners.size() - 1;
  for (size_t i = 0; i < edges; ++i) {
    const glm::ivec2 c0 = chain.corners[i], c1 = chain.corners[i + 1];
    glm::ivec2 a, b;
    if (c0.y == c1.y) {
      a = {std::min(c0.x, c1.x), c0.y - 1}, b = {a.x, c0.y};
    } else {
      a = {c0.x - 1, std::min(c0.y, c1.y)}, b = {c0.x, a.y};
    }
    const bool a_covered = canvas.covered(a.x, a.y), b_covered = canvas.covered(b.x, b.y);
    const float ta = a_covered ? dark(a.x, a.y) : 0.0f, tb = b_covered ? dark(b.x, b.y) : 0.0f;
    const bool a_near = a_covered && (!b_covered || canvas.depth(a.x, a.y) <= canvas.depth(b.x, b.y));
    const float tone = a_near ? ta : tb, contrast = std::abs(ta - tb);
    if (i == 0 && !chain.closed) {
      line.points.push_back(glm::vec2(c0));
      line.tone.push_back(tone);
      line.contrast.push_back(contrast);
    }
    line.points.push_back(0.5f * glm::vec2(c0 + c1));
    line.tone.push_back(tone);
    line.contrast.push_back(contrast);
    if (i + 1 == edges && !chain.closed) {
      line.points.push_back(glm::vec2(c1));
      line.tone.push_back(tone);
      line.contrast.push_back(contrast);
    }
  }
  return line;
}

// The raw outline of a visible crease piece: the darkness on it and across it, 1.5 px to either side.
OutlinePolyline crease_polyline(const CreaseTrace& trace, const Image<float>& dark) {
  OutlinePolyline line;
  const size_t n = trace.points.size();
  for (size_t i = 0; i < n; ++i) {
    const glm::vec2 p = trace.points[i];
    const glm::vec2 d = trace.points[std::min(i + 1, n - 1)] - trace.points[i > 0 ? i - 1 : 0];
    const float length = glm::length(d);
    const glm::vec2 side = length > 0.0f ? 1.5f * glm::vec2(-d.y, d.x) / length : glm::vec2(0.0f);
    const float left = sample_bilinear(dark, p + side), right = sample_bilinear(dark, p - side);
    line.points.push_back(p);
    line.tone.push_back(sample_bilinear(dark, p));
    line.contrast.push_back(std::abs(left - right));
  }
  return line;
}

OutlineStyle style_of(const InkOutlineParams& p, EdgeType type, int canvas_width) {
  OutlineStyle style;
  style.width = p.types[int(type) - 1].width * float(canvas_width);
  style.tone_weight = p.tone_weight;
  style.tone_full = p.tone_full;
  style.contrast_weight = p.contrast_weight;
  style.contrast_full = p.contrast_full;
  // Creases are exact projections: they need only a touch of the smoothing that removes pixel stairs.
  style.smoothing = type == EdgeType::crease ? 0.5f * p.smoothing : p.smoothing;
  style.simplify = p.simplify;
  style.min_length = type == EdgeType::crease
                         ? std::max(p.min_length, p.crease_min_length * float(canvas_width))
                         : p.min_length;
  style.min_width = p.min_width;
  return style;
}

void append(std::vector<OutlinePath>* out, EdgeType type, const OutlinePolyline& line,
            const OutlineStyle& style) {
  for (StrokePath& s : outline_strokes(line, style)) out->push_back({type, std::move(s)});
}

}  // namespace

std::vector<OutlinePath> extract_outlines(const Canvas& canvas, const Camera& camera, const Mesh& mesh,
                                          const InkOutlineParams& params, const Image<float>* tone) {
  validate(canvas, camera, params, tone);
  const int w = canvas.width, h = canvas.height;
  const bool creases_on = params.types[int(EdgeType::crease) - 1].enabled;
  // Independent passes: the back faces the canvas shows, the crease lines of the mesh, the darkness.
  Image<uint8_t> back;
  std::vector<CreaseLine> lines;
  Image<float> dark;
  parallel_for(3, 0, [&](size_t task) {
    if (task == 0 && params.two_sided_canvas) back = back_facing(canvas, camera, mesh);
    if (task == 1 && creases_on) lines = crease_lines(mesh, params.crease_degrees);
    if (task == 2) dark = darkness_image(canvas, tone);
  });
  const float crease_cosine = creases_on ? std::cos(params.crease_degrees * 3.14159265f / 180.0f) : -2.0f;
  const PlanarEdges edges = classify_edges(
      {canvas.object_id, canvas.depth, canvas.normal, params.two_sided_canvas ? &back : nullptr},
      {params.depth_jump, params.slope_allowance, crease_cosine});
  // One work item per type; each fills its own list, joined in type order.
  std::vector<OutlinePath> per_type[kEdgeTypes];
  parallel_for(kEdgeTypes, 0, [&](size_t k) {
    const EdgeType type = EdgeType(k + 1);
    if (!params.types[k].enabled) return;
    const OutlineStyle style = style_of(params, type, w);
    if (type != EdgeType::crease) {
      for (const PixelChain& chain : link_edges(edges, uint8_t(type)))
        append(&per_type[k], type, chain_polyline(chain, canvas, dark), style);
      return;
    }
    const Image<uint8_t> blocked = near_outlines(edges, w, h);
    const std::vector<CreaseTrace> traces =
        visible_creases(lines, canvas, camera, params.crease_depth_tolerance, 0.5f, &blocked);
    for (const CreaseTrace& trace : traces) append(&per_type[k], type, crease_polyline(trace, dark), style);
    for (const PixelChain& chain : link_edges(shading_creases(edges, traces, w, h), kCreaseType))
      append(&per_type[k], type, chain_polyline(chain, canvas, dark), style);
  });
  std::vector<OutlinePath> result;
  for (auto& list : per_type)
    for (OutlinePath& p : list) result.push_back(std::move(p));
  return result;
}

DrawingGroup outline_group(const std::vector<OutlinePath>& outlines, const std::string& id) {
  DrawingGroup group{id, {}};
  for (const OutlinePath& o : outlines) {
    std::vector<glm::vec2> polygon = stroke_outline(o.path);
    if (polygon.size() >= 3) group.polygons.push_back({std::move(polygon), Ink::black});
  }
  return group;
}

std::vector<std::vector<StrokePath>> outlines_by_object(const std::vector<OutlinePath>& outlines,
                                                        const Canvas& canvas, uint32_t objects) {
  std::vector<std::vector<StrokePath>> grouped(std::max(objects, 1u));
  for (const OutlinePath& outline : outlines) {
    const std::vector<glm::vec2>& points = outline.path.points;
    if (points.empty()) continue;
    const glm::vec2 middle = points[points.size() / 2];
    const int cx = int(std::floor(middle.x)), cy = int(std::floor(middle.y));
    int32_t object = 0;
    float nearest = std::numeric_limits<float>::infinity();
    for (int y = cy - 1; y <= cy + 1; ++y)
      for (int x = cx - 1; x <= cx + 1; ++x)
        if (canvas.object_id.contains(x, y) && canvas.covered(x, y) && canvas.depth(x, y) < nearest) {
          nearest = canvas.depth(x, y);
          object = canvas.object_id(x, y);
        }
    grouped[std::min(size_t(std::max(object, 0)), grouped.size() - 1)].push_back(outline.path);
  }
  return grouped;
}

}  // namespace relievo
