#include "render/outline_render.h"

#include <array>
#include <cstdint>

#include "canvas/raster.h"
#include "core/error.h"
#include "core/report.h"
#include "core/srgb.h"
#include "render/shading.h"

namespace relievo {
namespace {

enum Layer : uint8_t { kBackground = 0, kOutline = 1, kSurface = 2 };

}  // namespace

OutlineRender render_outline(const Mesh& mesh, const Camera& camera, const OutlineRenderParams& params) {
  Stopwatch clock;
  if (params.bands < 2) throw InputError("outline render", "toon bands must be at least 2");
  if (camera.width <= 0 || camera.height <= 0) throw InputError("outline render", "empty image size");
  const Mesh hull = inverted_hull(mesh, params.hull, camera.eye, camera.target);  // validates the mesh

  const int w = camera.width, h = camera.height;
  const glm::mat4 view = camera.view(), view_projection = camera.view_projection();
  const glm::mat3 normal_to_view = glm::mat3(view);  // a look-at view is a rotation plus translation
  Image<float> depth(w, h, 1.0f);
  Image<uint8_t> layer(w, h, kBackground);
  Image<glm::vec3> color(w, h, params.background);

  const auto clip_of = [&](const std::vector<glm::vec3>& positions) {
    std::vector<glm::vec4> clip(positions.size());
    for (size_t i = 0; i < positions.size(); ++i) clip[i] = view_projection * glm::vec4(positions[i], 1.0f);
    return clip;
  };

  // Pass 1: the hull (winding flipped, so its back faces are front faces here).
  RasterOptions hull_options;
  hull_options.cull = CullMode::back;
  if (params.silhouette_only) {
    hull_options.depth_test = DepthTest::always;
    hull_options.depth_write = false;
  }
  const std::vector<glm::vec4> hull_clip = clip_of(hull.positions);
  for (const glm::uvec3& t : hull.triangles)
    rasterize_triangle({hull_clip[t.x], hull_clip[t.y], hull_clip[t.z]}, depth, hull_options,
                       [&](const Fragment& f) {
                         layer(f.x, f.y) = kOutline;
                         color(f.x, f.y) = params.outline_color;
                       });

  // Pass 2: the model's front faces, toon-shaded.
  const glm::vec3 light = glm::normalize(params.light_direction);
  const std::vector<glm::vec4> model_clip = clip_of(mesh.positions);
  const bool has_normals = mesh.normals.size() == mesh.positions.size();
  RasterOptions model_options;  // back faces culled, depth less, written
  for (const glm::uvec3& t : mesh.triangles) {
    glm::vec3 face(0.0f, 0.0f, 1.0f);
    if (!has_normals) {
      const glm::vec3 cross =
          glm::cross(mesh.positions[t.y] - mesh.positions[t.x], mesh.positions[t.z] - mesh.positions[t.x]);
      if (glm::length(cross) > 0.0f) face = glm::normalize(cross);
    }
    const std::array<glm::vec3, 3> normals =
        has_normals ? std::array<glm::vec3, 3>{mesh.normals[t.x], mesh.normals[t.y], mesh.normals[t.z]}
                    : std::array<glm::vec3, 3>{face, face, face};
    rasterize_triangle(
        {model_clip[t.x], model_clip[t.y], model_clip[t.z]}, depth, model_options, [&](const Fragment& f) {
          const glm::vec3 b = f.barycentric;
          const glm::vec3 n_model = b.x * normals[0] + b.y * normals[1] + b.z * normals[2];
          const float length = glm::length(n_model);
          const glm::vec3 n =
              length > 0.0f ? normal_to_view * (n_model / length) : glm::vec3(0.0f, 0.0f, 1.0f);
          layer(f.x, f.y) = kSurface;
          color(f.x, f.y) = shade_toon(params.base_color, n, light, params.bands, params.ambient);
        });
  }

  OutlineRender result;
  result.image = Image<Rgb8>(w, h);
  for (size_t k = 0; k < color.pixels.size(); ++k) {
    result.image.pixels[k] = to_srgb8(color.pixels[k]);
    result.report.outline_pixels += layer.pixels[k] == kOutline;
    result.report.surface_pixels += layer.pixels[k] == kSurface;
  }
  result.report.ms = clock.elapsed_ms();
  return result;
}

}  // namespace relievo
