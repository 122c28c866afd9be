// Stroke paths on the surface (Winkenbach & Salesin 1996, §3.3.2–3.3.3): a hatching line n·(u, v) = s of
// one chart is cut out of the chart's triangles (marching triangles on the line coordinate), its pieces
// chained across shared, unseamed edges into parameter-domain polylines with a 3D position per vertex,
// subdivided until the tone between vertices varies little, broken at the silhouette (front- to
// back-facing faces; back-facing pieces are dropped, the model being solid) and clipped against the
// canvas G-buffer with the paper's three tests: the pixel shows the same object, a face of the same
// orientation, and a surface point at the same depth. Where visibility changes between vertices the
// change is found by bisection.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

#include "canvas/camera.h"
#include "canvas/canvas.h"
#include "core/image.h"
#include "mesh/mesh.h"
#include "penink/domain.h"
#include "penink/stretching.h"

namespace relievo {

/// One vertex of a stroke path.
struct PathVertex {
  glm::vec2 pixel{0.0f};     ///< canvas position, pixels
  glm::vec2 uv{0.0f};        ///< parameter-domain position
  glm::vec3 position{0.0f};  ///< model-space surface point
  float depth = 0.0f;        ///< view depth, camera units
  float tone = 0.0f;         ///< target tone at the vertex (the tone image at its pixel)
  uint32_t face = 0;         ///< the triangle it lies on
};

/// A visible piece of a hatching line, in order along the line.
struct SurfacePath {
  std::vector<PathVertex> vertices;
};

struct TraceParams {
  float max_step = 6.0f;       ///< longest path edge, pixels
  float min_step = 1.0f;       ///< edges this short are not split for tone
  float tone_change = 0.03f;   ///< a tone at an edge's midpoint this far from its ends' mean splits it
  float depth_tolerance = 0.005f;  ///< relative depth difference the same-depth test allows, plus the
                                   ///< depth change across one pixel there
};

/// Traces the lines of one direction per chart; built once per set of directions (it buckets the faces by
/// line coordinate).
class LineTracer {
 public:
  /// @pre canvas has surface layers; tone is canvas-sized; every reference outlives the tracer.
  LineTracer(const Mesh& mesh, const SurfaceDomain& domain, const Canvas& canvas, const Camera& camera,
             const Image<float>& tone, const std::vector<glm::vec2>& normals, const TraceParams& params = {});

  /// The visible pieces of the line normals[chart]·(u, v) = offset of `chart`.
  std::vector<SurfacePath> trace(uint32_t chart, float offset) const;

 private:
  struct Crossing;
  std::vector<std::vector<Crossing>> chains(uint32_t chart, float offset) const;
  PathVertex vertex_at(uint32_t face, glm::vec2 uv, glm::vec3 position) const;
  bool visible(const PathVertex& v) const;
  void add_segment(const PathVertex& a, const PathVertex& b, int depth, std::vector<PathVertex>* out) const;

  const Mesh& mesh_;
  const SurfaceDomain& domain_;
  const Canvas& canvas_;
  const Image<float>& tone_;
  Camera camera_;
  glm::mat4 view_;
  PixelProjection projection_;
  std::vector<glm::vec2> normals_;  ///< per chart: the lines' unit normal in uv
  TraceParams params_;
  std::vector<uint8_t> front_;            ///< per face: faces the camera
  Image<float> depth_slack_;              ///< per pixel: the same-depth test's tolerance
  std::vector<float> bucket_lo_, bucket_width_;  ///< per chart: the first bucket's s, bucket width
  std::vector<std::vector<std::vector<uint32_t>>> buckets_;  ///< per chart, per bucket: faces
};

}  // namespace relievo
