#include "lineart/frame_buffer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

#include "canvas/raster.h"
#include "core/error.h"
#include "core/parallel.h"
#include "mesh/normals.h"
#include "mesh/vertex_adjacency.h"

namespace relievo {

namespace {

constexpr int kBandRows = 16;  // rows per work item of the attribute pass

// Direction in pixel space of a model direction d at a model point p (the projection's derivative),
// given c = VP·(p, 1) and dc = VP·(d, 0): both are linear in the barycentric weights, so a fragment
// interpolates them from its corners instead of transforming its own point and direction.
glm::vec2 project_direction(glm::vec4 c, glm::vec4 dc, int width, int height) {
  const glm::vec2 dndc = (glm::vec2(dc) * c.w - glm::vec2(c) * dc.w) / (c.w * c.w);
  const glm::vec2 pixel(dndc.x * 0.5f * float(width), -dndc.y * 0.5f * float(height));
  const float length = glm::length(pixel);
  return length > 1e-12f && std::isfinite(length) ? pixel / length : glm::vec2(0.0f);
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
  // Clip-space positions and principal directions per vertex (a direction flipped to agree with a
  // triangle's first corner is the negated image, exactly).
  std::vector<glm::vec4> clip(n), clip_max(n), clip_min(n);
  for (size_t v = 0; v < n; ++v) {
    clip[v] = view_projection * glm::vec4(model.positions[v], 1.0f);
    clip_max[v] = view_projection * glm::vec4(curvatures.max_direction[v], 0.0f);
    clip_min[v] = view_projection * glm::vec4(curvatures.min_direction[v], 0.0f);
  }
  // Visibility: the nearest triangle and its weights at every pixel centre.
  Image<int32_t> face(fb.width, fb.height, -1);
  Image<glm::vec3> weights(fb.width, fb.height);
  {
    Image<float> depth(fb.width, fb.height, std::numeric_limits<float>::infinity());
    const RasterOptions options{CullMode::back, DepthTest::less, true};
    for (size_t f = 0; f < model.triangles.size(); ++f) {
      const glm::uvec3 t = model.triangles[f];
      rasterize_triangle({clip[t.x], clip[t.y], clip[t.z]}, depth, options, [&](const Fragment& fragment) {
        face(fragment.x, fragment.y) = int32_t(f);
        weights(fragment.x, fragment.y) = fragment.barycentric;
      });
    }
  }
  // The layers from the visible triangle, row bands in parallel.
  const auto resolve = [&](int x, int y) {
    const glm::uvec3 t = model.triangles[size_t(face(x, y))];
    const glm::vec3 b = weights(x, y);
    const glm::vec3 q = b.x * model.positions[t.x] + b.y * model.positions[t.y] + b.z * model.positions[t.z];
    const glm::vec3 nq = b.x * normals[t.x] + b.y * normals[t.y] + b.z * normals[t.z];
    const float nl = glm::length(nq);
    const glm::vec3 to_eye = glm::normalize(camera.eye - q);
    fb.facing(x, y) = nl > 0.0f ? glm::dot(nq / nl, to_eye) : 0.0f;
    const glm::vec4 c = b.x * clip[t.x] + b.y * clip[t.y] + b.z * clip[t.z];
    const auto projected = [&](const std::vector<glm::vec3>& field, const std::vector<glm::vec4>& image) {
      // The fields are sign-free: the corners are made to agree with the first.
      const glm::vec3& first = field[t.x];
      const glm::vec4 i1 = glm::dot(field[t.y], first) < 0.0f ? -image[t.y] : image[t.y];
      const glm::vec4 i2 = glm::dot(field[t.z], first) < 0.0f ? -image[t.z] : image[t.z];
      return project_direction(c, b.x * image[t.x] + b.y * i1 + b.z * i2, fb.width, fb.height);
    };
    fb.max_direction(x, y) = projected(curvatures.max_direction, clip_max);
    fb.min_direction(x, y) = projected(curvatures.min_direction, clip_min);
    const glm::vec3 k1(std::abs(curvatures.max_curvature[t.x]), std::abs(curvatures.max_curvature[t.y]),
                       std::abs(curvatures.max_curvature[t.z]));
    const glm::vec3 k2(std::abs(curvatures.min_curvature[t.x]), std::abs(curvatures.min_curvature[t.y]),
                       std::abs(curvatures.min_curvature[t.z]));
    fb.max_curvature(x, y) = glm::dot(b, k1);
    fb.min_curvature(x, y) = glm::dot(b, k2);
  };
  parallel_for(size_t((fb.height + kBandRows - 1) / kBandRows), 0, [&](size_t band) {
    const int y_end = std::min(fb.height, int(band + 1) * kBandRows);
    for (int y = int(band) * kBandRows; y < y_end; ++y)
      for (int x = 0; x < fb.width; ++x)
        if (face(x, y) >= 0) resolve(x, y);
  });
  // Pixels the canvas covers but this pass missed (none for the same camera and culling) keep facing 0.
  for (size_t i = 0; i < fb.facing.pixels.size(); ++i)
    if (fb.object_id.pixels[i] != kBackground && fb.facing.pixels[i] == -1.0f) fb.facing.pixels[i] = 0.0f;
  return fb;
}

}  // namespace relievo
