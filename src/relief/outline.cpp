#include "relief/outline.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "canvas/distance_transform.h"
#include "core/error.h"
#include "relief/contour.h"

namespace relievo {

namespace {

struct Mask {
  Image<float> inside;     ///< > 0 inside the closed union of footprints
  glm::vec2 origin{0.0f};  ///< pixel position of node (0, 0)
  float cell = 1.0f;
};

// Samples the closed footprint union on a node grid. The union's signed distance F is exact for capsules;
// the closing (dilate by r, then erode by r) is {x : dist(x, {F > r}) > r}, measured with the exact
// Euclidean distance transform of the cells outside the dilation. Taking max(−F, that − r) keeps the
// sub-pixel accuracy of F wherever the closing changes nothing.
Mask rasterize(std::span<const Footprint> footprints, const OutlineParams& params, float cell) {
  const float r = std::max(0.0f, params.closing_radius_px);
  glm::vec2 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
  for (const Footprint& f : footprints) {
    lo = glm::min(lo, f.center - glm::vec2(f.half_length));
    hi = glm::max(hi, f.center + glm::vec2(f.half_length));
  }
  const float margin = r + 3.0f * cell;
  lo -= margin;
  hi += margin;
  cell = std::max(cell, std::max(hi.x - lo.x, hi.y - lo.y) / float(std::max(8, params.max_mask_side)));
  Mask mask;
  mask.cell = cell;
  mask.origin = lo + 0.5f * cell;
  const int nx = std::max(2, int(std::ceil((hi.x - lo.x) / cell))),
            ny = std::max(2, int(std::ceil((hi.y - lo.y) / cell)));
  constexpr float kFar = 1e30f;
  Image<float> distance(nx, ny, kFar);
  // Nodes farther than r + 2 cells outside every footprint keep kFar: the closing decides them alone.
  const float reach = r + 2.0f * cell;
  // The nodes of box (grown by `grow`) on the grid, clipped to it: [i0, i1] × [j0, j1].
  const auto visit = [&](BoundingBox box, float grow, const auto& value) {
    const int i0 = std::max(0, int(std::floor((box.lo.x - grow - mask.origin.x) / cell)));
    const int i1 = std::min(nx - 1, int(std::ceil((box.hi.x + grow - mask.origin.x) / cell)));
    const int j0 = std::max(0, int(std::floor((box.lo.y - grow - mask.origin.y) / cell)));
    const int j1 = std::min(ny - 1, int(std::ceil((box.hi.y + grow - mask.origin.y) / cell)));
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) {
        float& d = distance(i, j);
        d = std::min(d, value(mask.origin + cell * glm::vec2(float(i), float(j))));
      }
  };
  for (const Footprint& f : footprints) {
    if (params.shape == FootprintShape::capsule && f.path_points >= 2) {
      // A curved capsule is the union of its segments' capsules: each segment visits its own box only.
      for (int k = 0; k + 1 < f.path_points; ++k) {
        const glm::vec2 a = f.path[size_t(k)], b = f.path[size_t(k + 1)];
        visit({glm::min(a, b), glm::max(a, b)}, f.half_width + reach,
              [&](glm::vec2 p) { return std::sqrt(centre_segment_distance2(f, k, p)) - f.half_width; });
      }
      continue;
    }
    visit(footprint_bounds(f, params.shape), reach,
          [&](glm::vec2 p) { return footprint_distance(f, p, params.shape); });
  }
  mask.inside = Image<float>(nx, ny);
  if (r <= 0.0f) {
    for (size_t k = 0; k < distance.pixels.size(); ++k) mask.inside.pixels[k] = -distance.pixels[k];
    return mask;
  }
  Image<uint8_t> beyond_dilation(nx, ny);
  for (size_t k = 0; k < distance.pixels.size(); ++k)
    beyond_dilation.pixels[k] = distance.pixels[k] > r ? 1 : 0;
  const Image<float> squared = squared_distance_transform(beyond_dilation);
  for (size_t k = 0; k < distance.pixels.size(); ++k) {
    const float eroded = std::sqrt(squared.pixels[k]) * cell - r - 0.5f * cell;
    mask.inside.pixels[k] = std::max(-distance.pixels[k], eroded);
  }
  return mask;
}

std::vector<glm::vec2> to_relief(std::span<const glm::vec2> loop, int w, int h) {
  std::vector<glm::vec2> out(loop.size());
  // Pixels are y down, relief y up: reversing keeps the orientation (outer counter-clockwise).
  for (size_t k = 0; k < loop.size(); ++k) out[k] = pixel_to_relief(loop[loop.size() - 1 - k], w, h);
  return out;
}

struct Piece {
  std::vector<glm::vec2> outer;               ///< pixels
  std::vector<std::vector<glm::vec2>> holes;  ///< pixels
};

// Builds the relief-space polygon of a piece: simplify, resample at `edge` px (or keep the simplified
// loops when edge ≤ 0), convert. Returns false when the result is not simple.
bool polygon_of(const std::vector<std::vector<glm::vec2>>& simplified, float edge, float min_separation_px,
                bool with_holes, const OutlineParams& params, int w, int h, Polygon* out) {
  Polygon polygon;
  const size_t loops = with_holes ? simplified.size() : 1;
  for (size_t l = 0; l < loops; ++l) {
    const std::vector<glm::vec2>& source = simplified[l];
    const std::vector<glm::vec2> loop =
        edge > 0.0f ? resample_closed(source, edge, params.min_loop_points, params.max_polygon_points)
                    : source;
    polygon.add_loop(to_relief(loop, w, h));
  }
  if (!is_simple(polygon, min_separation_px / float(w))) return false;
  *out = std::move(polygon);
  return true;
}

// The footprints of the group's strokes; false (with out->skip_reason set) on a bad stroke index.
bool gather_footprints(std::span<const Stroke> strokes, const Group& group, const OutlineParams& params,
                       Outline* out) {
  for (uint32_t index : group.strokes) {
    if (index >= strokes.size()) {
      out->skip_reason = kSkipBadStrokeIndex;
      return false;
    }
    Footprint f;
    if (stroke_footprint(strokes[index], params.min_width_px, &f))
      out->footprints.push_back(f);
    else
      ++out->report.invalid_strokes;
  }
  return true;
}

// Traces the mask, moves the loops to pixels and sorts them into outer loops (positive area) and holes;
// each hole goes to the smallest piece containing it.
std::vector<Piece> trace_pieces(const Mask& mask, const OutlineParams& params, OutlineReport* report) {
  std::vector<Piece> pieces;
  std::vector<std::vector<glm::vec2>> holes;
  for (std::vector<glm::vec2>& loop : contour_loops(mask.inside)) {
    for (glm::vec2& p : loop) p = mask.origin + mask.cell * p;
    const double area = 0.5 * signed_area2(loop);
    if (area > 0.0) {
      ++report->pieces;
      if (area < double(params.min_area_px))
        ++report->dropped_pieces;
      else
        pieces.push_back({std::move(loop), {}});
    } else if (-area < double(params.min_hole_area_px)) {
      ++report->filled_holes;
    } else {
      holes.push_back(std::move(loop));
    }
  }
  for (std::vector<glm::vec2>& hole : holes) {
    size_t best = pieces.size();
    double best_area = std::numeric_limits<double>::max();
    for (size_t p = 0; p < pieces.size(); ++p) {
      const double area = signed_area2(pieces[p].outer);
      if (area < best_area && contains(pieces[p].outer, hole[0])) best = p, best_area = area;
    }
    if (best == pieces.size()) {
      ++report->filled_holes;
      continue;
    }
    pieces[best].holes.push_back(std::move(hole));
  }
  return pieces;
}

// The polygon of one piece: simplified loops resampled at `edge` px; when that is not simple, finer edges
// (while the point budget allows), then the simplified loops as they are, then the outer loop alone.
// False when nothing works.
bool piece_polygon(const Piece& piece, float edge, const OutlineParams& params, int w, int h,
                   OutlineReport* report, Polygon* polygon) {
  std::vector<std::vector<glm::vec2>> simplified;
  double total_perimeter = 0.0;
  const auto add = [&](const std::vector<glm::vec2>& loop) {
    std::vector<glm::vec2> s = simplify_closed(loop, params.simplify_px);
    if (s.size() < 3 || std::abs(signed_area2(s)) <= 0.0) s = loop;
    total_perimeter += perimeter(s);
    simplified.push_back(std::move(s));
  };
  add(piece.outer);
  for (const auto& hole : piece.holes) add(hole);
  const float piece_edge =
      std::max(edge, float(total_perimeter / double(std::max(3, params.max_polygon_points))));
  const float min_separation = 0.05f * piece_edge;
  const auto fits = [&](float e) {
    return total_perimeter / double(e) <= double(params.max_polygon_points) + 0.5;
  };
  bool ok = polygon_of(simplified, piece_edge, min_separation, true, params, w, h, polygon);
  for (float e : {0.5f * piece_edge, 0.25f * piece_edge}) {
    if (ok || !fits(e)) break;
    ++report->repairs;
    ok = polygon_of(simplified, e, min_separation * 0.5f, true, params, w, h, polygon);
  }
  if (!ok) {
    ++report->repairs;
    ok = polygon_of(simplified, 0.0f, min_separation * 0.25f, true, params, w, h, polygon);
  }
  if (!ok && !piece.holes.empty()) {
    ++report->repairs;
    ok = polygon_of(simplified, piece_edge, min_separation, false, params, w, h, polygon);
    if (ok) report->filled_holes += piece.holes.size();
  }
  return ok;
}

}  // namespace

Outline outline_footprints(std::vector<Footprint> footprints, int canvas_width, int canvas_height,
                           const OutlineParams& params) {
  if (canvas_width <= 0 || canvas_height <= 0)
    throw InputError("canvas", "size " + std::to_string(canvas_width) + "x" + std::to_string(canvas_height) +
                                   " is not positive");
  Outline out;
  out.footprints = std::move(footprints);
  out.report.footprints = out.footprints.size();
  if (out.footprints.empty()) {
    out.skip_reason = kSkipEmptyGroup;
    return out;
  }
  std::vector<float> widths;
  double width_sum = 0.0;
  for (const Footprint& f : out.footprints) {
    widths.push_back(2.0f * f.half_width);
    width_sum += 2.0 * double(f.half_width);
  }
  std::nth_element(widths.begin(), widths.begin() + long(widths.size() / 2), widths.end());
  const float median_width = widths[widths.size() / 2];
  const float mean_width = float(width_sum / double(widths.size()));
  const float cell =
      params.cell_px > 0.0f ? params.cell_px : std::clamp(mean_width / 4.0f, 1.0f / 8.0f, 1.0f);

  const Mask mask = rasterize(out.footprints, params, cell);
  out.report.mask_width = mask.inside.width;
  out.report.mask_height = mask.inside.height;
  out.report.cell_px = mask.cell;

  const std::vector<Piece> pieces = trace_pieces(mask, params, &out.report);
  if (pieces.empty()) {
    out.skip_reason = kSkipTooSmall;
    return out;
  }
  const float edge =
      params.edge_length_px > 0.0f ? params.edge_length_px : std::clamp(0.35f * median_width, 0.75f, 4.0f);
  out.report.edge_length_px = edge;
  for (const Piece& piece : pieces) {
    Polygon polygon;
    if (!piece_polygon(piece, edge, params, canvas_width, canvas_height, &out.report, &polygon)) {
      ++out.report.unrepairable;
      continue;
    }
    out.report.holes += polygon.loop_count() - 1;
    out.polygons.push_back(std::move(polygon));
  }
  if (out.polygons.empty()) out.skip_reason = kSkipNotSimple;
  return out;
}

Outline outline_group(std::span<const Stroke> strokes, const Group& group, int canvas_width,
                      int canvas_height, const OutlineParams& params) {
  if (canvas_width <= 0 || canvas_height <= 0)
    throw InputError("canvas", "size " + std::to_string(canvas_width) + "x" + std::to_string(canvas_height) +
                                   " is not positive");
  Outline gathered;
  if (!gather_footprints(strokes, group, params, &gathered)) return gathered;
  Outline out = outline_footprints(std::move(gathered.footprints), canvas_width, canvas_height, params);
  out.report.invalid_strokes = gathered.report.invalid_strokes;
  return out;
}

}  // namespace relievo
