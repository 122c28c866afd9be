#include "lineart/frame_buffer.h"

#include <array>
#include <cmath>
#include <limits>
#include <string>

#include "canvas/raster.h"
#include "core/error.h"
#include "mesh/normals.h"
#include "mesh/vertex_adjacency.h"

namespace relievo {

namespace {

// Direction in pixel space of a model direction d at a model point p (the projection's derivative),
// given c = VP·(p, 1) and dc = VP·(d, 0): both are linear in the barycentric weights, so a fragment
// interpolates them from its corners instead of transforming its own point and direction.
glm::vec2 project_direction(glm::vec4 c, glm::vec4 dc, int width, int height) {
  const glm::vec2 dndc = (glm::vec2(dc) * c.w - glm::vec2(c) * dc.w) / (c.w * c.w);
  const glm::vec2 pixel(dndc.x * 0.5f * float(width), -dndc.y * 0.5f * float(height));
  const float length = glm::length(pixel);
  return length > 1e-12f && std::isfinite(length) ? pixel / length : glm::vec2(0.0f);
}

// The three corner directions made sign-consistent with the first (the fields are sign-free).
std::array<glm::vec3, 3> aligned(const std::vector<glm::vec3>& field, const glm::uvec3& t) {
  std::array<glm::vec3, 3> d = {field[t.x], field[t.y], field[t.z]};
  for (int k = 1; k < 3; ++k)
    if (glm::dot(d[k], d[0]) < 0.0f) d[k] = -d[k];
  return d;
}

void reset_layers(const Canvas& canvas, EnhancedFrameBuffer* fb) {
  const int w = canvas.width, h = canvas.height;
  fb->width = w;
  fb->height = h;
  fb->shade.reset(w, h, 1.0f);
  for (size_t i = 0; i < fb->shade.pixels.size(); ++i)
    if (canvas.object_id.pixels[i] != kBackground)
      fb->shade.pixels[i] = glm::clamp(canvas.shade.pixels[i].x, 0.0f, 1.0f);
  fb->normal = canvas.normal;
  fb->depth = canvas.depth;
  fb->object_id = canvas.object_id;
  fb->silhouette = canvas.silhouette;
  fb->facing.reset(w, h, -1.0f);
  fb->max_direction.reset(w, h, glm::vec2(0.0f));
  fb->min_direction.reset(w, h, glm::vec2(0.0f));
  fb->max_curvature.reset(w, h, 0.0f);
  fb->min_curvature.reset(w, h, 0.0f);
}

}  // namespace

PrincipalCurvatures smoothed_curvatures(const Mesh& model, int iterations) {
  if (iterations <= 0) return principal_curvatures(model);
  Mesh smooth;
  smooth.positions = model.positions;
  smooth.triangles = model.triangles;
  const VertexAdjacency adjacency = vertex_adjacency(model.positions, model.triangles);
  std::vector<glm::vec3> group_position(adjacency.group_count()), next(adjacency.group_count());
  for (size_t g = 0; g < adjacency.group_count(); ++g)
    group_position[g] = model.positions[adjacency.representative[g]];
  for (int it = 0; it < iterations; ++it) {
    for (uint32_t g = 0; g < adjacency.group_count(); ++g) {
      glm::vec3 sum(0.0f);
      for (const uint32_t* n = adjacency.begin(g); n != adjacency.end(g); ++n) sum += group_position[*n];
      const size_t degree = adjacency.degree(g);
      next[g] =
          degree ? group_position[g] + 0.5f * (sum / float(degree) - group_position[g]) : group_position[g];
    }
    group_position.swap(next);
  }
  for (size_t v = 0; v < smooth.positions.size(); ++v)
    smooth.positions[v] = group_position[adjacency.group[v]];
  smooth.normals = vertex_normals(smooth.positions, smooth.triangles);
  return principal_curvatures(smooth);
}

EnhancedFrameBuffer enhanced_frame_buffer(const Mesh& model, const Canvas& canvas, const Camera& camera,
                                          const PrincipalCurvatures& curvatures) {
  const size_t n = model.positions.size();
  if (curvatures.max_direction.size() != n || curvatures.min_direction.size() != n ||
      curvatures.max_curvature.size() != n || curvatures.min_curvature.size() != n)
    throw InputError("principal curvatures have " + std::to_string(curvatures.max_direction.size()) +
                     " entries for " + std::to_string(n) + " vertices");
  if (camera.width != canvas.width || camera.height != canvas.height)
    throw InputError("the camera and the canvas differ in size");
  EnhancedFrameBuffer fb;
  reset_layers(canvas, &fb);
  const std::vector<glm::vec3> normals =
      model.normals.size() == n ? model.normals : vertex_normals(model.positions, model.triangles);
  const glm::mat4 view_projection = camera.view_projection();
  Image<float> depth(fb.width, fb.height, std::numeric_limits<float>::infinity());
  const RasterOptions options{CullMode::back, DepthTest::less, true};
  for (const glm::uvec3& t : model.triangles) {
    const std::array<glm::vec3, 3> p = {model.positions[t.x], model.positions[t.y], model.positions[t.z]};
    const std::array<glm::vec4, 3> clip = {view_projection * glm::vec4(p[0], 1.0f),
                                           view_projection * glm::vec4(p[1], 1.0f),
                                           view_projection * glm::vec4(p[2], 1.0f)};
    const std::array<glm::vec3, 3> dmax = aligned(curvatures.max_direction, t);
    const std::array<glm::vec3, 3> dmin = aligned(curvatures.min_direction, t);
    std::array<glm::vec4, 3> clip_max, clip_min;
    for (int k = 0; k < 3; ++k) {
      clip_max[size_t(k)] = view_projection * glm::vec4(dmax[size_t(k)], 0.0f);
      clip_min[size_t(k)] = view_projection * glm::vec4(dmin[size_t(k)], 0.0f);
    }
    const glm::vec3 k1(std::abs(curvatures.max_curvature[t.x]), std::abs(curvatures.max_curvature[t.y]),
                       std::abs(curvatures.max_curvature[t.z]));
    const glm::vec3 k2(std::abs(curvatures.min_curvature[t.x]), std::abs(curvatures.min_curvature[t.y]),
                       std::abs(curvatures.min_curvature[t.z]));
    rasterize_triangle(clip, depth, options, [&](const Fragment& f) {
      const glm::vec3 b = f.barycentric;
      const glm::vec3 q = b.x * p[0] + b.y * p[1] + b.z * p[2];
      const glm::vec3 nq = b.x * normals[t.x] + b.y * normals[t.y] + b.z * normals[t.z];
      const float nl = glm::length(nq);
      const glm::vec3 to_eye = glm::normalize(camera.eye - q);
      fb.facing(f.x, f.y) = nl > 0.0f ? glm::dot(nq / nl, to_eye) : 0.0f;
      const glm::vec4 c = b.x * clip[0] + b.y * clip[1] + b.z * clip[2];
      fb.max_direction(f.x, f.y) = project_direction(
          c, b.x * clip_max[0] + b.y * clip_max[1] + b.z * clip_max[2], fb.width, fb.height);
      fb.min_direction(f.x, f.y) = project_direction(
          c, b.x * clip_min[0] + b.y * clip_min[1] + b.z * clip_min[2], fb.width, fb.height);
      fb.max_curvature(f.x, f.y) = glm::dot(b, k1);
      fb.min_curvature(f.x, f.y) = glm::dot(b, k2);
    });
  }
  // Pixels the canvas covers but this pass missed (none for the same camera and culling) keep facing 0.
  for (size_t i = 0; i < fb.facing.pixels.size(); ++i)
    if (fb.object_id.pixels[i] != kBackground && fb.facing.pixels[i] == -1.0f) fb.facing.pixels[i] = 0.0f;
  return fb;
}

}  // namespace relievo
