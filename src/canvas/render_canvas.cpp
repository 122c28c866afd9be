#include "canvas/render_canvas.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

#include "canvas/contour_field.h"
#include "canvas/distance_transform.h"
#include "canvas/raster.h"
#include "canvas/silhouette.h"
#include "core/error.h"
#include "core/report.h"

namespace relievo {

namespace {

constexpr int kMaxCanvasSide = 1 << 15;  // keeps the rasterizer's guard band within its fixed-point range

void validate(const Mesh& mesh, const CanvasParams& params) {
  if (mesh.positions.empty() || mesh.triangles.empty())
    throw InputError("the mesh has no " + std::string(mesh.positions.empty() ? "vertices" : "triangles") +
                     ": nothing to render");
  const size_t n = mesh.positions.size();
  for (const glm::uvec3& t : mesh.triangles)
    if (t.x >= n || t.y >= n || t.z >= n)
      throw InputError("a triangle refers to vertex " + std::to_string(std::max({t.x, t.y, t.z})) +
                       " of a mesh with " + std::to_string(n) + " vertices");
  if (!mesh.face_objects.empty() && mesh.face_objects.size() != mesh.triangles.size())
    throw InputError("face_objects has " + std::to_string(mesh.face_objects.size()) + " entries for " +
                     std::to_string(mesh.triangles.size()) + " triangles");
  if (params.principal_directions && params.principal_directions->size() != n)
    throw InputError("principal_directions has " + std::to_string(params.principal_directions->size()) +
                     " entries for " + std::to_string(n) + " vertices");
}

Camera choose_camera(const Mesh& mesh, const CanvasParams& params) {
  Camera camera;
  if (params.camera) {
    camera = *params.camera;
  } else {
    FramingParams framing = params.framing;
    framing.width = params.width;
    framing.height = params.height > 0 ? params.height : params.width;
    if (params.width <= 0 || params.height < 0)
      throw InputError("canvas size must be positive, got " + std::to_string(params.width) + "x" +
                       std::to_string(params.height));
    camera = frame_bounding_sphere(bounding_sphere(mesh), framing);
  }
  if (camera.width <= 0 || camera.height <= 0 || camera.width > kMaxCanvasSide || camera.height > kMaxCanvasSide)
    throw InputError("canvas size must lie in [1, " + std::to_string(kMaxCanvasSide) + "], got " +
                     std::to_string(camera.width) + "x" + std::to_string(camera.height));
  if (!(camera.near_plane > 0.0f && camera.far_plane > camera.near_plane))
    throw InputError("camera clipping planes must satisfy 0 < near < far");
  return camera;
}

// Direction in pixel space of the model-space direction d at model point p (the projection's derivative).
glm::vec2 project_direction(const glm::mat4& view_projection, glm::vec3 p, glm::vec3 d, int width, int height) {
  const glm::vec4 c = view_projection * glm::vec4(p, 1.0f), dc = view_projection * glm::vec4(d, 0.0f);
  const glm::vec2 dndc = (glm::vec2(dc) * c.w - glm::vec2(c) * dc.w) / (c.w * c.w);
  const glm::vec2 pixel(dndc.x * 0.5f * float(width), -dndc.y * 0.5f * float(height));
  const float length = glm::length(pixel);
  return length > 1e-12f && std::isfinite(length) ? pixel / length : glm::vec2(0.0f);
}

}  // namespace

CanvasResult render_canvas(const Mesh& mesh, const CanvasParams& params) {
  validate(mesh, params);
  CanvasResult result;
  result.camera = choose_camera(mesh, params);
  const Camera& camera = result.camera;
  const int w = camera.width, h = camera.height;
  Stopwatch clock;

  const glm::mat4 view = camera.view(), view_projection = camera.projection() * view;
  const glm::mat3 view_rotation(view);  // lookAt is rigid: normals transform like directions
  const size_t n = mesh.positions.size();
  std::vector<glm::vec4> clip(n);
  std::vector<glm::vec3> view_position(n);
  for (size_t i = 0; i < n; ++i) {
    clip[i] = view_projection * glm::vec4(mesh.positions[i], 1.0f);
    view_position[i] = glm::vec3(view * glm::vec4(mesh.positions[i], 1.0f));
  }

  // Visibility pass. To touch no extra memory, the layers double as its buffers: depth holds the window
  // depth, object_id the triangle index and normal the barycentric weights until the resolve below.
  Canvas& canvas = result.canvas;
  canvas.width = w;
  canvas.height = h;
  canvas.depth = Image<float>(w, h, std::numeric_limits<float>::infinity());
  canvas.object_id = Image<int32_t>(w, h, kBackground);
  canvas.normal = Image<glm::vec3>(w, h, glm::vec3(0.0f));
  RasterOptions options;
  options.cull = params.cull_back_faces ? CullMode::back : CullMode::none;
  CanvasReport& report = result.report;
  int32_t* triangle_of = canvas.object_id.pixels.data();
  glm::vec3* weights_of = canvas.normal.pixels.data();
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    const glm::uvec3 t = mesh.triangles[f];
    const RasterOutcome outcome =
        rasterize_triangle({clip[t.x], clip[t.y], clip[t.z]}, canvas.depth, options, [&](const Fragment& fragment) {
          const size_t i = size_t(fragment.y) * size_t(w) + size_t(fragment.x);
          triangle_of[i] = int32_t(f);
          weights_of[i] = fragment.barycentric;
        });
    if (outcome == RasterOutcome::drawn) ++report.triangles_drawn;
    else if (outcome == RasterOutcome::culled) ++report.triangles_culled;
    else ++report.triangles_clipped;
  }

  // Resolve: interpolate the attributes of the visible triangle at every covered pixel.
  canvas.shade = Image<glm::vec3>(w, h, glm::vec3(0.0f));
  canvas.albedo = Image<glm::vec3>(w, h, glm::vec3(0.0f));
  canvas.detail = Image<float>(w, h, 0.0f);
  const bool principal = params.principal_directions != nullptr;
  if (principal) canvas.principal_direction = Image<glm::vec2>(w, h, glm::vec2(0.0f));
  const bool vertex_normals = mesh.normals.size() == n, vertex_colors = mesh.colors.size() == n;
  const float distance = glm::length(camera.eye - camera.target);
  const glm::vec3 default_light = distance * glm::vec3(-0.5f, 0.7f, 0.2f);
  const glm::vec3 light = params.light_position.value_or(default_light);
  const glm::vec3 light_direction = glm::normalize(
      params.light_position ? light : default_light - glm::vec3(0.0f, 0.0f, -distance));
  for (size_t i = 0; i < canvas.object_id.pixels.size(); ++i) {
    const int32_t f = canvas.object_id.pixels[i];
    if (f < 0) continue;
    ++report.covered_pixels;
    const glm::uvec3 t = mesh.triangles[size_t(f)];
    const glm::vec3 b = canvas.normal.pixels[i];
    const glm::vec3 p = b.x * view_position[t.x] + b.y * view_position[t.y] + b.z * view_position[t.z];
    const glm::vec3 face = glm::cross(view_position[t.y] - view_position[t.x], view_position[t.z] - view_position[t.x]);
    glm::vec3 normal = vertex_normals ? view_rotation * (b.x * mesh.normals[t.x] + b.y * mesh.normals[t.y] +
                                                         b.z * mesh.normals[t.z])
                                      : face;
    const float normal_length = glm::length(normal);
    normal = normal_length > 0.0f ? normal / normal_length : glm::normalize(face);
    if (!params.cull_back_faces && glm::dot(face, p) > 0.0f) normal = -normal;  // back face: two-sided
    const glm::vec4 color = vertex_colors ? b.x * mesh.colors[t.x] + b.y * mesh.colors[t.y] + b.z * mesh.colors[t.z]
                                          : glm::vec4(0.5f, 0.5f, 0.5f, 1.0f);
    const glm::vec3 albedo = glm::clamp(glm::vec3(color), 0.0f, 1.0f);
    const glm::vec3 to_light = params.directional_light ? light_direction : glm::normalize(light - p);
    const float lambert = std::max(0.0f, glm::dot(normal, to_light));
    canvas.normal.pixels[i] = normal;
    canvas.depth.pixels[i] = -p.z;
    canvas.albedo.pixels[i] = albedo;
    canvas.shade.pixels[i] = albedo * (params.ambient + params.diffuse * lambert);
    canvas.detail.pixels[i] = std::clamp(color.r, 0.0f, 1.0f);
    canvas.object_id.pixels[i] = int32_t(mesh.object_of(size_t(f)));
    if (principal) {
      const std::vector<glm::vec3>& d = *params.principal_directions;
      // Directions are sign-free: align the corners with the first before blending.
      const glm::vec3 d0 = d[t.x];
      const glm::vec3 d1 = glm::dot(d[t.y], d0) < 0.0f ? -d[t.y] : d[t.y];
      const glm::vec3 d2 = glm::dot(d[t.z], d0) < 0.0f ? -d[t.z] : d[t.z];
      const glm::vec3 model_point =
          b.x * mesh.positions[t.x] + b.y * mesh.positions[t.y] + b.z * mesh.positions[t.z];
      canvas.principal_direction.pixels[i] =
          project_direction(view_projection, model_point, b.x * d0 + b.y * d1 + b.z * d2, w, h);
    }
  }
  if (report.covered_pixels == 0)
    throw InputError("the model covers no pixel of the canvas (" + std::to_string(w) + "x" + std::to_string(h) +
                     ", " + std::to_string(mesh.triangles.size()) + " triangles: " +
                     std::to_string(report.triangles_culled) + " back-facing, " +
                     std::to_string(report.triangles_clipped) + " outside the view or degenerate)");

  SilhouetteParams silhouette;
  silhouette.depth_discontinuity = params.depth_discontinuity;
  canvas.silhouette = silhouette_pixels(canvas.object_id, canvas.depth, silhouette);
  for (uint8_t s : canvas.silhouette.pixels) report.silhouette_pixels += s;
  report.raster_ms = clock.lap_ms();

  canvas.silhouette_distance = distance_transform(canvas.silhouette);
  canvas.distance_gradient = unit_gradient(canvas.silhouette_distance);
  canvas.tangent = contour_tangent(canvas.distance_gradient);
  report.distance_ms = clock.lap_ms();
  return result;
}

}  // namespace relievo
