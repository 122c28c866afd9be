#include "lineart/ridges.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/parallel.h"
#include "core/report.h"
#include "relief/outline.h"

namespace relievo {

namespace {

// One capsule per centreline segment, as wide as the segment's mean width: their union is the ink of
// the piece with round ends, and a closed loop of ink becomes a ring (a polygon with a hole).
std::vector<Footprint> piece_footprints(const StrokePath& piece, const RidgeParams& params) {
  std::vector<Footprint> footprints;
  const size_t n = std::min(piece.points.size(), piece.widths.size());
  for (size_t i = 1; i < n; ++i) {
    const glm::vec2 a = piece.points[i - 1], b = piece.points[i];
    const float width = 0.5f * (piece.widths[i - 1] + piece.widths[i]);
    if (!std::isfinite(a.x) || !std::isfinite(a.y) || !std::isfinite(b.x) || !std::isfinite(b.y) ||
        !std::isfinite(width))
      continue;
    const float length = glm::length(b - a);
    Footprint f;
    f.center = 0.5f * (a + b);
    f.direction = length > 0.0f ? (b - a) / length : glm::vec2(1.0f, 0.0f);
    f.half_width = 0.5f * std::max(width, params.min_width_px);
    f.half_length = 0.5f * length + f.half_width;
    f.color = params.color;
    footprints.push_back(f);
  }
  return footprints;
}

// The outline edge length of a piece: edge_widths times its median width, pixels.
float edge_length(std::vector<Footprint> footprints, const RidgeParams& params) {
  if (footprints.empty()) return 1.0f;
  const auto middle = footprints.begin() + long(footprints.size() / 2);
  std::nth_element(footprints.begin(), middle, footprints.end(),
                   [](const Footprint& a, const Footprint& b) { return a.half_width < b.half_width; });
  return std::clamp(params.edge_widths * 2.0f * middle->half_width, 0.75f, 8.0f);
}

struct PieceOutput {
  std::vector<StrokeMesh> meshes;
  std::map<std::string, size_t> skipped;
  MeshingTimes times;
  size_t holes = 0;
};

PieceOutput raise_piece(const StrokePath& piece, uint32_t index, int width, int height,
                        const ReliefParams& relief, const RidgeParams& params) {
  PieceOutput o;
  Stopwatch clock;
  std::vector<Footprint> footprints = piece_footprints(piece, params);
  ReliefParams piece_relief = relief;
  piece_relief.outline.edge_length_px = edge_length(footprints, params);
  const Outline outline = outline_footprints(std::move(footprints), width, height, piece_relief.outline);
  o.times.outline = clock.lap_ms();
  if (!outline.skip_reason.empty()) {
    ++o.skipped[outline.skip_reason];
    return o;
  }
  if (outline.report.unrepairable) o.skipped[kSkipNotSimple] += outline.report.unrepairable;
  for (const Polygon& polygon : outline.polygons) {
    StrokeMesh mesh;
    std::string reason;
    // No footprints: every vertex takes the ridge colour.
    if (!mesh_polygon(polygon, {}, params.color, piece_relief, &mesh, &reason, &o.times)) {
      ++o.skipped[reason];
      continue;
    }
    o.holes += polygon.loop_count() - 1;
    mesh.group = index;
    o.meshes.push_back(std::move(mesh));
  }
  return o;
}

}  // namespace

void validate(const RidgeParams& p) {
  if (!(p.ridge_height >= 0.0001f && p.ridge_height <= 0.05f))
    throw InputError("lineart.ridge_height", "must lie in [0.0001, 0.05] canvas widths");
  if (!(p.spacing > 0.0f && p.spacing <= 0.1f))
    throw InputError("lineart.spacing", "must lie in (0, 0.1] canvas widths");
  if (!(p.min_width_px > 0.0f) || !(p.edge_widths > 0.0f) || p.profile_samples < 0 || p.max_mask_side < 8 ||
      p.smooth_iterations < 0)
    throw InputError("lineart.ridges",
                     "min_width_px and edge_widths must be positive, max_mask_side at "
                     "least 8, profile_samples and smooth_iterations not negative");
}

Ridges engrave_ridges(const std::vector<StrokePath>& pieces, int width, int height,
                      const RidgeParams& params) {
  validate(params);
  if (width <= 0 || height <= 0)
    throw InputError("canvas",
                     "size " + std::to_string(width) + "x" + std::to_string(height) + " is not positive");
  ReliefParams relief;
  relief.outline.closing_radius_px = 0.0f;  // neighbouring lines stay apart
  relief.outline.min_width_px = params.min_width_px;
  relief.outline.max_mask_side = params.max_mask_side;
  relief.inflate.height_ratio = 2.0f * params.ridge_height / params.spacing;
  relief.inflate.profile_samples = params.profile_samples;
  relief.smooth.iterations = params.smooth_iterations;

  Stopwatch wall;
  std::vector<PieceOutput> outputs(pieces.size());
  parallel_for(pieces.size(), params.threads, [&](size_t i) {
    outputs[i] = raise_piece(pieces[i], uint32_t(i), width, height, relief, params);
  });

  Ridges result;
  RidgeReport& report = result.report;
  report.pieces = pieces.size();
  report.height_ratio = relief.inflate.height_ratio;
  for (PieceOutput& o : outputs) {
    for (const auto& [reason, count] : o.skipped) report.skipped[reason] += count;
    report.ms.add_stages(o.times);
    report.holes += o.holes;
    for (StrokeMesh& mesh : o.meshes) {
      report.vertices += mesh.positions.size();
      report.triangles += mesh.triangles.size();
      for (const glm::vec3& p : mesh.positions) report.height_max = std::max(report.height_max, p.z);
      result.meshes.push_back(std::move(mesh));
    }
  }
  report.ridges = result.meshes.size();
  report.ms.wall = wall.elapsed_ms();
  return result;
}

}  // namespace relievo
