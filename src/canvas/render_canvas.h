// render_canvas: rasterizes a painted mesh into the Canvas G-buffer (canvas.h) on the CPU: visibility
// pass (z-buffer, perspective-correct barycentrics, top-left rule), attribute resolve, silhouettes, exact
// distance transform to the silhouettes, its gradient and the contour tangent field.
#pragma once

#include <glm/glm.hpp>

#include <cstddef>
#include <optional>
#include <vector>

#include "canvas/camera.h"
#include "canvas/canvas.h"
#include "canvas/tile_order.h"
#include "mesh/mesh.h"

namespace relievo {

/// Where the albedo (and so the target and the strokes' colours) comes from. The vertex colours are the
/// control channel (red = detail) and become colour only with `vertex`.
enum class AlbedoSource {
  automatic,  ///< the material's base-colour texture × its factor where it has one, else the factor,
              ///< else (no material) base_color
  texture,    ///< the base-colour texture × factor where there is one, base_color everywhere else
  vertex,     ///< the interpolated vertex colour (the red channel then tints the picture as well)
  base,       ///< base_color everywhere, materials ignored
};

struct CanvasParams {
  int width = 1024;                        ///< canvas width, pixels
  int height = 0;                          ///< canvas height, pixels; 0 = width
  FramingParams framing;                   ///< auto-framing (its width/height are replaced by the above)
  std::optional<Camera> camera;            ///< when set, used as is instead of framing (and its width/height
                                           ///< replace the above)
  std::optional<glm::vec3> light_position; ///< view-space point light position (camera units), or with
                                           ///< directional_light the view-space direction toward the light;
                                           ///< default: a key light above-left of the camera, at
                                           ///< d * (-0.5, 0.7, 0.2) for a camera-to-target distance d
  bool directional_light = false;          ///< treat light_position as a direction (default: toward the
                                           ///< default point light from the target)
  float ambient = 0.25f;                   ///< ambient term of the shade, in [0, 1]
  float diffuse = 0.75f;                   ///< weight of the Lambert term: shade = ambient + diffuse·N·L,
                                           ///< target = albedo × shade
  bool cull_back_faces = true;             ///< skip back faces (off: two-sided, normals flipped toward the eye)
  const std::vector<glm::vec3>* principal_directions = nullptr;  ///< optional #V model-space directions
                                           ///< (sign-free), projected into Canvas::principal_direction
  float depth_discontinuity = 0.05f;       ///< relative depth jump between neighbours that is a silhouette
  AlbedoSource albedo_source = AlbedoSource::automatic;  ///< see AlbedoSource
  glm::vec3 base_color{0.86f, 0.80f, 0.70f};  ///< linear RGB albedo where no material gives one (see AlbedoSource)
};

/// Diagnostics of one render.
struct CanvasReport {
  size_t covered_pixels = 0;     ///< pixels showing the model
  size_t silhouette_pixels = 0;  ///< pixels marked as silhouette
  size_t triangles_drawn = 0;    ///< triangles scanned (not culled, not outside the view)
  size_t triangles_culled = 0;   ///< back faces skipped
  size_t triangles_clipped = 0;  ///< triangles entirely outside the view volume or degenerate on screen
  double raster_ms = 0.0;        ///< transform, visibility pass, attribute resolve and silhouettes
  double appearance_ms = 0.0;    ///< of raster_ms: materials and texture sampling into the albedo, and the
                                 ///< normal maps bending the normals
  double distance_ms = 0.0;      ///< distance transform, gradient and tangent
};

struct CanvasResult {
  Canvas canvas;
  Camera camera;  ///< the camera used (auto-framed unless given)
  CanvasReport report;
};

/// Renders the G-buffer of a mesh. Missing colours count as grey 0.5 (detail 0.5); missing or mis-sized
/// normals are replaced by face normals. The albedo follows params.albedo_source; materials with
/// base-colour textures are sampled with perspective-correct coordinates, bilinear within mip levels
/// chosen from each pixel's footprint (see appearance.h).
/// @throws InputError for an empty mesh, out-of-range indices, a zero-radius bounding sphere, a bad size
///         or a mis-sized principal_directions, and when the model covers no pixel of the canvas.
CanvasResult render_canvas(const Mesh& mesh, const CanvasParams& params = {});

/// Renders canvases one after another, keeping its working memory (transformed vertices, draw order)
/// between calls and reusing the layers of the result it is given: re-rendering at the same size (a
/// viewer following the camera) allocates nothing after the first frame.
class CanvasRenderer {
 public:
  /// As render_canvas, into `result` (its layers are resized and overwritten). On an exception `result`
  /// holds no valid canvas.
  void render(const Mesh& mesh, const CanvasParams& params, CanvasResult* result);

 private:
  /// One transformed vertex: everything a fragment interpolates, in one cache line.
  struct alignas(64) Vertex {
    glm::vec4 clip;
    glm::vec3 position;  ///< view space
    glm::vec3 normal;    ///< view space, as given (zero without vertex normals)
    glm::vec4 color;
  };
  /// Fills clip_ and vertices_ from the mesh.
  void transform_vertices(const Mesh& mesh, const glm::mat4& view, const glm::mat4& projection);
  /// The visibility pass: every triangle, in screen-tile order, into the z-buffer and the interpolated
  /// layers of `canvas` (sized and cleared).
  void draw_triangles(const Mesh& mesh, const CanvasParams& params, const glm::mat4& view_projection,
                      Canvas* canvas, CanvasReport* report);

  std::vector<glm::vec4> clip_;
  std::vector<Vertex> vertices_;
  Image<int32_t> face_id_;  ///< per-pixel face index, for the appearance pass and the normal maps
  ScreenTileOrder order_;
};

}  // namespace relievo
