#include "canvas/render_canvas.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <type_traits>

#include "canvas/appearance.h"
#include "canvas/normal_map.h"
#include "canvas/contour_field.h"
#include "canvas/distance_transform.h"
#include "canvas/raster.h"
#include "canvas/silhouette.h"
#include "core/error.h"
#include "core/report.h"

// The fragment code must be inlined into the scan loop (GCC's heuristics otherwise call it per pixel).
#if defined(__GNUC__)
#define RELIEVO_INLINE __attribute__((always_inline))
#else
#define RELIEVO_INLINE
#endif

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
  if (camera.width <= 0 || camera.height <= 0 || camera.width > kMaxCanvasSide ||
      camera.height > kMaxCanvasSide)
    throw InputError("canvas size must lie in [1, " + std::to_string(kMaxCanvasSide) + "], got " +
                     std::to_string(camera.width) + "x" + std::to_string(camera.height));
  if (!(camera.near_plane > 0.0f && camera.far_plane > camera.near_plane))
    throw InputError("camera clipping planes must satisfy 0 < near < far");
  return camera;
}

// Direction in pixel space of the model-space direction d at model point p (the projection's derivative).
glm::vec2 project_direction(const glm::mat4& view_projection, glm::vec3 p, glm::vec3 d, int width,
                            int height) {
  const glm::vec4 c = view_projection * glm::vec4(p, 1.0f), dc = view_projection * glm::vec4(d, 0.0f);
  const glm::vec2 dndc = (glm::vec2(dc) * c.w - glm::vec2(c) * dc.w) / (c.w * c.w);
  const glm::vec2 pixel(dndc.x * 0.5f * float(width), -dndc.y * 0.5f * float(height));
  const float length = glm::length(pixel);
  return length > 1e-12f && std::isfinite(length) ? pixel / length : glm::vec2(0.0f);
}

// Sizes and clears the layers a render writes (depth holds window depth until resolve_pixels).
void reset_layers(int w, int h, bool principal, Canvas* canvas) {
  canvas->width = w;
  canvas->height = h;
  canvas->depth.reset(w, h, std::numeric_limits<float>::infinity());
  canvas->object_id.reset(w, h, kBackground);
  canvas->normal.reset(w, h);
  canvas->shade.reset(w, h);
  canvas->albedo.reset(w, h);
  canvas->target.reset(w, h);
  canvas->detail.reset(w, h);
  if (principal)
    canvas->principal_direction.reset(w, h);
  else
    canvas->principal_direction = Image<glm::vec2>();
}

// Finishes the visible pixels in order: window depth → view depth (ndc z = (f + n) / (f - n) -
// 2 f n / ((f - n) w), solved for w), the view-space point on the pixel centre's ray at that depth, and
// its lighting (shade, and target = albedo × shade). Shading here rather than per fragment keeps the rasterizer's inner loop small. Returns the
// number of covered pixels.
size_t resolve_pixels(const Camera& camera, const glm::mat4& camera_projection, const CanvasParams& params,
                      Canvas* canvas) {
  const int w = camera.width, h = camera.height;
  const float distance = glm::length(camera.eye - camera.target);
  const glm::vec3 default_light = distance * glm::vec3(-0.5f, 0.7f, 0.2f);
  const glm::vec3 light = params.light_position.value_or(default_light);
  const glm::vec3 light_direction =
      glm::normalize(params.light_position ? light : default_light - glm::vec3(0.0f, 0.0f, -distance));
  const float ambient = params.ambient, diffuse = params.diffuse;
  const bool directional = params.directional_light;
  const float near = camera.near_plane, far = camera.far_plane;
  const float depth_scale = 2.0f * far * near, depth_offset = far + near, depth_slope = far - near;
  const float infinity = std::numeric_limits<float>::infinity();
  const float ray_x = 1.0f / camera_projection[0][0], ray_y = 1.0f / camera_projection[1][1];
  const int32_t* object = canvas->object_id.pixels.data();
  const glm::vec3 *normal = canvas->normal.pixels.data(), *albedo = canvas->albedo.pixels.data();
  glm::vec3 *shade = canvas->shade.pixels.data(), *target = canvas->target.pixels.data();
  float* depth = canvas->depth.pixels.data();
  size_t covered = 0;
  for (int y = 0; y < h; ++y) {
    const float ndc_y = 1.0f - 2.0f * (float(y) + 0.5f) / float(h);
    for (int x = 0; x < w; ++x) {
      const size_t i = size_t(y) * size_t(w) + size_t(x);
      if (object[i] == kBackground) {
        depth[i] = infinity;
        continue;
      }
      ++covered;
      const float view_depth = depth_scale / (depth_offset - (2.0f * depth[i] - 1.0f) * depth_slope);
      depth[i] = view_depth;
      const float ndc_x = 2.0f * (float(x) + 0.5f) / float(w) - 1.0f;
      const glm::vec3 p(ndc_x * ray_x * view_depth, ndc_y * ray_y * view_depth, -view_depth);
      const glm::vec3 to_light = directional ? light_direction : glm::normalize(light - p);
      const float lambert = std::max(0.0f, glm::dot(normal[i], to_light));
      const float light_amount = ambient + diffuse * lambert;
      shade[i] = glm::vec3(light_amount);
      target[i] = albedo[i] * light_amount;
    }
  }
  return covered;
}

// True when the albedo comes from the mesh's materials (the appearance pass runs).
bool uses_materials(const Mesh& mesh, const CanvasParams& params) {
  return (params.albedo_source == AlbedoSource::automatic || params.albedo_source == AlbedoSource::texture) &&
         has_appearance(mesh);
}

// True when the rasterizer records each pixel's face: for the appearance pass or the normal maps.
bool records_faces(const Mesh& mesh, const CanvasParams& params) {
  return uses_materials(mesh, params) || has_normal_maps(mesh);
}

}  // namespace

CanvasResult render_canvas(const Mesh& mesh, const CanvasParams& params) {
  CanvasResult result;
  CanvasRenderer().render(mesh, params, &result);
  return result;
}

void CanvasRenderer::transform_vertices(const Mesh& mesh, const glm::mat4& view,
                                        const glm::mat4& projection) {
  const glm::mat3 view_rotation(view);  // lookAt is rigid: normals transform like directions
  const size_t n = mesh.positions.size();
  const bool vertex_normals = mesh.normals.size() == n, vertex_colors = mesh.colors.size() == n;
  const glm::vec4 grey(0.5f, 0.5f, 0.5f, 1.0f);
  clip_.resize(n);
  vertices_.resize(n);
  for (size_t i = 0; i < n; ++i) {
    Vertex& v = vertices_[i];
    const glm::vec3 view_position(view * glm::vec4(mesh.positions[i], 1.0f));
    clip_[i] = v.clip = projection * glm::vec4(view_position, 1.0f);
    v.position = view_position;
    v.normal = vertex_normals ? view_rotation * mesh.normals[i] : glm::vec3(0.0f);
    v.color = vertex_colors ? mesh.colors[i] : grey;
  }
}

void CanvasRenderer::draw_triangles(const Mesh& mesh, const CanvasParams& params,
                                    const glm::mat4& view_projection, Canvas* canvas, CanvasReport* report) {
  const int w = canvas->width, h = canvas->height;
  const bool vertex_normals = mesh.normals.size() == mesh.positions.size();
  const bool two_sided = !params.cull_back_faces;
  // Triangles are drawn in screen-tile order, so the frame buffer and the vertices are visited coherently
  // whatever the mesh's face order; back faces are culled there already.
  const std::vector<uint32_t>& order = order_.sort(mesh.triangles, clip_, w, h, two_sided);
  report->triangles_culled = order_.culled();

  // The z-buffer keeps the nearest fragment, which writes the interpolated layers: an overdrawn pixel is
  // written again, instead of a second pass gathering vertex data per pixel.
  RasterOptions options;
  options.cull = CullMode::none;
  // Locals, not members, in the fragment code: the compiler cannot keep a member in a register across
  // the float stores below (they might alias it).
  const bool use_vertex_color = params.albedo_source == AlbedoSource::vertex;
  const glm::vec3 base_color = glm::clamp(params.base_color, 0.0f, 1.0f);
  const bool principal = params.principal_directions != nullptr;
  // Meshes with materials also record each pixel's face, for the appearance pass and the normal maps.
  const bool faces = records_faces(mesh, params);
  if (faces) face_id_.reset(w, h, -1);
  int32_t* out_face = faces ? face_id_.pixels.data() : nullptr;
  int32_t* out_object = canvas->object_id.pixels.data();
  glm::vec3 *out_normal = canvas->normal.pixels.data(), *out_albedo = canvas->albedo.pixels.data();
  float* out_detail = canvas->detail.pixels.data();
  glm::vec2* out_principal = principal ? canvas->principal_direction.pixels.data() : nullptr;
  const std::vector<glm::uvec3>& sorted = order_.sorted_triangles();
  for (size_t k = 0; k < order.size(); ++k) {
    const uint32_t f = order[k];
    const glm::uvec3 t = sorted[k];
    const Vertex &v0 = vertices_[t.x], &v1 = vertices_[t.y], &v2 = vertices_[t.z];
    const std::array<glm::vec4, 3> triangle_clip = {v0.clip, v1.clip, v2.clip};
    const bool front = !two_sided || raster_detail::front_facing(triangle_clip);  // culled ones are gone
    const glm::vec3 p0 = v0.position, p1 = v1.position, p2 = v2.position;
    // The face normal stands in for missing or vanishing vertex normals.
    const glm::vec3 face = glm::cross(p1 - p0, p2 - p0);
    const float face_length = glm::length(face);
    // Two-sided lighting: a back face is lit on its other side.
    const float flip = front ? 1.0f : -1.0f;
    const glm::vec3 face_normal = flip * (face_length > 0.0f ? face / face_length : face);
    const glm::vec3 n0 = vertex_normals ? flip * v0.normal : face_normal;
    const glm::vec3 n1 = vertex_normals ? flip * v1.normal : face_normal;
    const glm::vec3 n2 = vertex_normals ? flip * v2.normal : face_normal;
    const glm::vec3 c0(v0.color), c1(v1.color), c2(v2.color);
    const int32_t object = int32_t(mesh.object_of(f));
    glm::vec3 d0(0.0f), d1(0.0f), d2(0.0f);
    if (principal) {
      // Directions are sign-free: align the corners with the first before blending.
      const std::vector<glm::vec3>& d = *params.principal_directions;
      d0 = d[t.x];
      d1 = glm::dot(d[t.y], d0) < 0.0f ? -d[t.y] : d[t.y];
      d2 = glm::dot(d[t.z], d0) < 0.0f ? -d[t.z] : d[t.z];
    }
    const RasterOutcome outcome = rasterize_triangle(
        triangle_clip, canvas->depth, options, [&](const Fragment& fragment) RELIEVO_INLINE {
          const size_t i = size_t(fragment.y) * size_t(w) + size_t(fragment.x);
          const glm::vec3 b = fragment.barycentric;
          glm::vec3 normal = b.x * n0 + b.y * n1 + b.z * n2;
          const float normal_squared = glm::dot(normal, normal);
          normal = normal_squared > 0.0f ? normal * (1.0f / std::sqrt(normal_squared)) : face_normal;
          const glm::vec3 color = glm::clamp(b.x * c0 + b.y * c1 + b.z * c2, 0.0f, 1.0f);
          out_object[i] = object;
          out_normal[i] = normal;
          out_albedo[i] = use_vertex_color ? color : base_color;
          if (out_face) out_face[i] = int32_t(f);
          out_detail[i] = color.r;
          if (out_principal)
            out_principal[i] = project_direction(
                view_projection,
                b.x * mesh.positions[t.x] + b.y * mesh.positions[t.y] + b.z * mesh.positions[t.z],
                b.x * d0 + b.y * d1 + b.z * d2, w, h);
        });
    if (outcome == RasterOutcome::drawn)
      ++report->triangles_drawn;
    else if (outcome == RasterOutcome::culled)
      ++report->triangles_culled;
    else
      ++report->triangles_clipped;
  }
}

void CanvasRenderer::render(const Mesh& mesh, const CanvasParams& params, CanvasResult* result) {
  validate(mesh, params);
  result->camera = choose_camera(mesh, params);
  result->report = CanvasReport{};
  const Camera& camera = result->camera;
  const int w = camera.width, h = camera.height;
  CanvasReport& report = result->report;
  Canvas& canvas = result->canvas;
  Stopwatch clock;

  const glm::mat4 view = camera.view(), camera_projection = camera.projection();
  transform_vertices(mesh, view, camera_projection);
  reset_layers(w, h, params.principal_directions != nullptr, &canvas);
  draw_triangles(mesh, params, camera_projection * view, &canvas, &report);
  if (uses_materials(mesh, params)) {
    Stopwatch appearance_clock;
    AppearanceParams appearance;
    appearance.factors = params.albedo_source == AlbedoSource::automatic;
    resolve_appearance(mesh, clip_, face_id_, appearance, &canvas.albedo);
    report.appearance_ms = appearance_clock.lap_ms();
  }
  if (has_normal_maps(mesh)) {
    Stopwatch normal_clock;
    apply_normal_maps(mesh, view, clip_, face_id_, &canvas.normal);
    report.appearance_ms += normal_clock.lap_ms();
  }
  report.covered_pixels = resolve_pixels(camera, camera_projection, params, &canvas);
  if (report.covered_pixels == 0)
    throw InputError("the model covers no pixel of the canvas (" + std::to_string(w) + "x" +
                     std::to_string(h) + ", " + std::to_string(mesh.triangles.size()) +
                     " triangles: " + std::to_string(report.triangles_culled) + " back-facing, " +
                     std::to_string(report.triangles_clipped) + " outside the view or degenerate)");

  SilhouetteParams silhouette;
  silhouette.depth_discontinuity = params.depth_discontinuity;
  silhouette_pixels(canvas.object_id, canvas.depth, silhouette, &canvas.silhouette);
  for (uint8_t s : canvas.silhouette.pixels) report.silhouette_pixels += s;
  report.raster_ms = clock.lap_ms();

  distance_transform(canvas.silhouette, &canvas.silhouette_distance);
  unit_gradient(canvas.silhouette_distance, &canvas.distance_gradient);
  contour_tangent(canvas.distance_gradient, &canvas.tangent);
  report.distance_ms = clock.lap_ms();
}

}  // namespace relievo
