#include "relief/build_meshes.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/parallel.h"
#include "core/report.h"
#include "mesh/normals.h"
#include "relief/spine_jags.h"
#include "relief/triangulate.h"

namespace relievo {

namespace {

// The cheap check every finished mesh passes before it is handed on: finite, every triangle facing up.
bool sane(const StrokeMesh& mesh) {
  for (const glm::vec3& p : mesh.positions)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z) || p.z < 0.0f) return false;
  for (const glm::uvec3& t : mesh.triangles) {
    const glm::vec3 a = mesh.positions[t.x], b = mesh.positions[t.y], c = mesh.positions[t.z];
    if (!((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x) > 0.0f)) return false;
  }
  return !mesh.triangles.empty();
}

struct GroupOutput {
  std::vector<StrokeMesh> meshes;
  std::map<std::string, size_t> skipped;
  MeshingTimes times;
  MeshingReport counts;  ///< only the counters mesh_polygon fills
  size_t outline_repairs = 0;
};

}  // namespace

bool mesh_polygon(const Polygon& polygon, std::span<const Footprint> relief_footprints,
                  glm::vec3 fallback_color, const ReliefParams& params, StrokeMesh* out,
                  std::string* skip_reason, MeshingTimes* times, MeshingReport* counts) {
  MeshingTimes local;
  Stopwatch clock;
  // Work about the polygon's centre: float coordinates then resolve the stroke's own detail, not its
  // position on the canvas. The origin is added back at the end.
  glm::vec2 lo = polygon.points.empty() ? glm::vec2(0.0f) : polygon.points[0], hi = lo;
  for (const glm::vec2& q : polygon.points) lo = glm::min(lo, q), hi = glm::max(hi, q);
  const glm::vec2 origin = 0.5f * (lo + hi);
  Polygon centred = polygon;
  for (glm::vec2& q : centred.points) q -= origin;
  std::vector<Footprint> footprints(relief_footprints.begin(), relief_footprints.end());
  for (Footprint& f : footprints) {
    f.center -= origin;
    for (int k = 0; k < f.path_points; ++k) f.path[size_t(k)] -= origin;
  }
  const TriangulateResult flat = triangulate(centred);
  local.triangulate = clock.lap_ms();
  if (!flat.ok()) {
    *skip_reason = kSkipTriangulation;
    if (times) times->add_stages(local);
    return false;
  }
  const SpineMesh spine_mesh = spine(flat.mesh, params.spine);
  local.spine = clock.lap_ms();
  InflateParams inflate_params = params.inflate;
  inflate_params.normals = params.smooth.iterations <= 0;  // else computed once, after smoothing
  InflateResult inflated = inflate(spine_mesh, footprints, fallback_color, inflate_params, params.outline.shape);
  local.inflate = clock.lap_ms();
  StrokeMesh& mesh = inflated.mesh;
  SmoothReport smoothed;
  if (params.smooth.iterations > 0) {
    smoothed = smooth(&mesh, params.smooth);
    // Smoothing may notch the crest again; the jag fix keeps its promise on the final surface.
    // The spine edges join spine-mesh vertices only, which come first in the stroke mesh.
    if (inflate_params.fix_jags) {
      std::vector<glm::vec2> xy(spine_mesh.vertices.size());
      std::vector<float> z(xy.size());
      for (size_t v = 0; v < xy.size(); ++v) xy[v] = glm::vec2(mesh.positions[v]), z[v] = mesh.positions[v].z;
      if (raise_spine_dips(spine_mesh.spine_edges, xy, z) > 0)
        for (size_t v = 0; v < xy.size(); ++v) mesh.positions[v].z = z[v];
    }
    mesh.normals = fast_vertex_normals(mesh.positions, mesh.triangles);
  }
  // Back to canvas space; the outline vertices become exactly the polygon's points again.
  for (size_t v = 0; v < mesh.positions.size(); ++v)
    mesh.positions[v] = v < polygon.points.size() ? glm::vec3(polygon.points[v], 0.0f)
                                                  : mesh.positions[v] + glm::vec3(origin, 0.0f);
  local.smooth = clock.lap_ms();
  if (times) times->add_stages(local);
  if (counts) {
    counts->spine_vertices += inflated.report.spine_vertices;
    counts->fan_retreats += spine_mesh.report.fan_retreats;
    counts->swaps += spine_mesh.report.swaps;
    counts->smoothing_held_back += smoothed.held_back;
  }
  if (!sane(mesh)) {
    *skip_reason = kSkipInvalidMesh;
    return false;
  }
  *out = std::move(mesh);
  return true;
}

MeshingResult build_stroke_meshes(const std::vector<Stroke>& strokes, const std::vector<Group>& groups,
                                  int canvas_width, int canvas_height, const ReliefParams& relief_params,
                                  Style style) {
  // The style's height ratio wherever the parameters leave it open.
  ReliefParams params = relief_params;
  if (params.inflate.height_ratio <= 0.0f) params.inflate.height_ratio = height_ratio(style);
  if (canvas_width <= 0 || canvas_height <= 0)
    throw InputError("canvas", "size " + std::to_string(canvas_width) + "x" + std::to_string(canvas_height) +
                                   " is not positive");
  validate_brush_marks(params.marks);
  Stopwatch wall;
  std::vector<GroupOutput> outputs(groups.size());
  parallel_for(groups.size(), params.threads, [&](size_t g) {
    GroupOutput& o = outputs[g];
    const Group& group = groups[g];
    Stopwatch clock;
    const Outline outline = outline_group(strokes, group, canvas_width, canvas_height, params.outline);
    o.times.outline = clock.lap_ms();
    o.outline_repairs = outline.report.repairs;
    if (!outline.skip_reason.empty()) {
      ++o.skipped[outline.skip_reason];
      return;
    }
    if (outline.report.unrepairable) o.skipped[kSkipNotSimple] += outline.report.unrepairable;
    std::vector<Footprint> footprints;
    footprints.reserve(outline.footprints.size());
    for (const Footprint& f : outline.footprints)
      footprints.push_back(footprint_in_relief(f, canvas_width, canvas_height));
    for (const Polygon& polygon : outline.polygons) {
      StrokeMesh mesh;
      std::string reason;
      if (!mesh_polygon(polygon, footprints, group.mean_color, params, &mesh, &reason, &o.times, &o.counts)) {
        ++o.skipped[reason];
        continue;
      }
      mesh.group = uint32_t(g);
      mesh.weight = group.weight;
      mesh.layer = group.layer;
      mesh.marks = params.marks;
      if (mesh.footprint_of.size() == mesh.positions.size())
        mesh.footprints = footprints;
      else
        mesh.footprint_of.clear();
      o.meshes.push_back(std::move(mesh));
    }
  });

  MeshingResult result;
  MeshingReport& report = result.report;
  report.groups = groups.size();
  report.height_ratio = params.inflate.height_ratio;
  double volume = 0.0, area = 0.0;
  for (GroupOutput& o : outputs) {
    if (!o.meshes.empty()) ++report.meshed;
    for (const auto& [reason, count] : o.skipped) report.skipped[reason] += count;
    report.ms.add_stages(o.times);
    report.spine_vertices += o.counts.spine_vertices;
    report.fan_retreats += o.counts.fan_retreats;
    report.swaps += o.counts.swaps;
    report.smoothing_held_back += o.counts.smoothing_held_back;
    report.outline_repairs += o.outline_repairs;
    for (StrokeMesh& mesh : o.meshes) {
      report.vertices += mesh.positions.size();
      report.triangles += mesh.triangles.size();
      for (const glm::uvec3& t : mesh.triangles) {
        const glm::vec3 a = mesh.positions[t.x], b = mesh.positions[t.y], c = mesh.positions[t.z];
        const double w = 0.5 * double((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
        volume += w * double(a.z + b.z + c.z) / 3.0;
        area += w;
      }
      for (const glm::vec3& p : mesh.positions) report.height_max = std::max(report.height_max, p.z);
      result.meshes.push_back(std::move(mesh));
    }
  }
  report.meshes = result.meshes.size();
  report.height_mean = area > 0.0 ? float(volume / area) : 0.0f;
  report.ms.wall = wall.elapsed_ms();
  return result;
}

}  // namespace relievo
