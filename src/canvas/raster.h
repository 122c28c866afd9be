// raster: a small, exact triangle rasterizer with OpenGL semantics, for CPU renders that must match GL
// shaders (the canvas G-buffer, CPU outline renders).
//
//  - Input either in clip space (rasterize_triangle: culling, near/far and guard-band clipping, viewport
//    mapping as in camera.h) or already in pixel space (rasterize_screen_triangle: no clipping).
//  - Vertices are snapped to 1/256 pixel (kSubpixelBits) and edge functions are evaluated exactly in 64-bit
//    integers, stepped incrementally over the pixel bounding box.
//  - Top-left fill rule: a pixel is covered when its centre (x + 0.5, y + 0.5) lies strictly inside the
//    triangle, or exactly on a top or left edge. Triangles sharing an edge (with bit-identical vertices)
//    neither leave a gap nor cover a pixel twice.
//  - Depth: window depth (ndc.z * 0.5 + 0.5, smaller is closer), interpolated linearly in screen space as
//    GL does, tested and written against a caller-owned depth buffer (cleared to 1 or +inf).
//  - The fragment callback receives perspective-correct barycentric weights of the triangle's three input
//    vertices (also across clipping), so any vertex attribute is interpolated as Σ b_i a_i.
//
// Front faces are counter-clockwise in normalised device coordinates (y up), the OpenGL default; in pixel
// space (y down) they appear clockwise.
#pragma once

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <type_traits>

#include "core/image.h"

namespace relievo {

/// Which faces to discard before rasterization.
enum class CullMode { none, back, front };

/// Depth comparison of a fragment against the depth buffer.
enum class DepthTest { less, less_equal, always };

struct RasterOptions {
  CullMode cull = CullMode::back;          ///< discard back faces (default), front faces, or none
  DepthTest depth_test = DepthTest::less;  ///< fragment passes when its depth compares true to the buffer
  bool depth_write = true;                 ///< passing (and not discarded) fragments write their depth
};

/// A vertex in pixel space.
struct ScreenVertex {
  glm::vec2 pixel{0.0f};  ///< pixel coordinates, x right, y down, pixel centres at +0.5
  float depth = 0.0f;     ///< window depth in [0, 1] (any value linear in screen space works)
  float inv_w = 1.0f;     ///< 1 / clip w, > 0 (1 for all three vertices gives affine interpolation)
};

/// One covered pixel of one triangle, passed to the fragment callback after the depth test.
struct Fragment {
  int x = 0;                ///< pixel column
  int y = 0;                ///< pixel row
  float depth = 0.0f;       ///< interpolated window depth at the pixel centre
  glm::vec3 barycentric{};  ///< perspective-correct weights of the triangle's three input vertices, sum 1
};

/// What happened to one triangle.
enum class RasterOutcome {
  drawn,       ///< scanned (it may still cover no pixel centre)
  culled,      ///< discarded by the cull mode
  clipped,     ///< entirely outside the view volume or the viewport
  degenerate,  ///< zero area after snapping to the sub-pixel grid
};

inline constexpr int kSubpixelBits = 8;  ///< vertex snapping: 1/256 pixel

/// Clip-space position → pixel-space vertex for a width × height viewport (requires clip.w > 0).
ScreenVertex to_screen(const glm::vec4& clip, int width, int height);

namespace raster_detail {

/// Edge functions and interpolation constants of one snapped, positively oriented triangle.
struct Setup {
  int x0 = 0, y0 = 0, x1 = -1, y1 = -1;  ///< inclusive pixel bounding box, clamped to the viewport
  int64_t edge[3] = {0, 0, 0};           ///< biased edge values at the centre of pixel (x0, y0)
  int64_t step_x[3] = {0, 0, 0};         ///< change per pixel to the right
  int64_t step_y[3] = {0, 0, 0};         ///< change per pixel down
  float inv_area = 0.0f;                 ///< 1 / (twice the area in fixed-point units)
  float depth0 = 0.0f, depth_d1 = 0.0f, depth_d2 = 0.0f;  ///< z0, z1 - z0, z2 - z0
  float inv_w[3] = {1.0f, 1.0f, 1.0f};
  bool swapped = false;  ///< vertices 1 and 2 were exchanged to orient the triangle
  bool front = false;    ///< counter-clockwise in NDC
};

/// Snaps and orients a pixel-space triangle; returns its outcome (drawn = ready to scan).
RasterOutcome setup_triangle(const std::array<ScreenVertex, 3>& v, int width, int height, CullMode cull,
                             Setup* setup);

/// A clipped polygon: up to 9 vertices, each with its clip position and barycentric weights of the
/// original triangle.
struct ClippedPolygon {
  std::array<glm::vec4, 9> clip{};
  std::array<glm::vec3, 9> barycentric{};
  int count = 0;
};

/// True when the clip-space triangle is counter-clockwise in NDC, i.e. faces the camera.
bool front_facing(const std::array<glm::vec4, 3>& clip);

inline constexpr float kGuardBand = 8.0f;  ///< x and y are clipped only beyond 8 × the view (in NDC)

/// Outcode of a clip-space vertex: bits 0-5 outside the near, far, x and y planes of the view volume,
/// bits 6-9 outside the guard-band x and y planes. NaN counts as outside everything.
inline unsigned outcode(const glm::vec4& c) {
  const float g = kGuardBand * c.w;
  return unsigned(!(c.z + c.w >= 0.0f)) | unsigned(!(c.w - c.z >= 0.0f)) << 1 |
         unsigned(!(c.w - c.x >= 0.0f)) << 2 | unsigned(!(c.w + c.x >= 0.0f)) << 3 |
         unsigned(!(c.w - c.y >= 0.0f)) << 4 | unsigned(!(c.w + c.y >= 0.0f)) << 5 |
         unsigned(!(g - c.x >= 0.0f)) << 6 | unsigned(!(g + c.x >= 0.0f)) << 7 |
         unsigned(!(g - c.y >= 0.0f)) << 8 | unsigned(!(g + c.y >= 0.0f)) << 9;
}
inline constexpr unsigned kViewPlanes = 0x3fu;         ///< trivial reject when all three share one
inline constexpr unsigned kClipPlanes = 0x3u | 0x3c0u;  ///< planes actually clipped against

/// Clips against the planes in `planes` (kClipPlanes bits: near, far, guard band); returns false when
/// nothing is left.
bool clip_triangle(const std::array<glm::vec4, 3>& clip, unsigned planes, ClippedPolygon* polygon);

/// Scans a set-up triangle; `to_input` maps sub-triangle weights to the input triangle's (clipping).
template <bool kMapped, DepthTest kTest, class Fn>
void scan(const Setup& s, Image<float>& depth, bool depth_write, const glm::mat3& to_input, Fn& fn) {
  int64_t row0 = s.edge[0], row1 = s.edge[1], row2 = s.edge[2];
  const size_t stride = size_t(depth.width);
  float* depth_row = depth.pixels.data() + size_t(s.y0) * stride;
  for (int y = s.y0; y <= s.y1; ++y, depth_row += stride) {
    int64_t e0 = row0, e1 = row1, e2 = row2;
    row0 += s.step_y[0];
    row1 += s.step_y[1];
    row2 += s.step_y[2];
    int x = s.x0;
    // Skip to the row's covered span, then fill it: the triangle is convex.
    for (; x <= s.x1 && (e0 | e1 | e2) < 0; ++x, e0 += s.step_x[0], e1 += s.step_x[1], e2 += s.step_x[2]) {
    }
    for (; x <= s.x1 && (e0 | e1 | e2) >= 0; ++x, e0 += s.step_x[0], e1 += s.step_x[1], e2 += s.step_x[2]) {
      const float l1 = float(e1) * s.inv_area, l2 = float(e2) * s.inv_area;
      const float z = s.depth0 + l1 * s.depth_d1 + l2 * s.depth_d2;
      float& stored = depth_row[x];
      if constexpr (kTest == DepthTest::less) {
        if (!(z < stored)) continue;
      } else if constexpr (kTest == DepthTest::less_equal) {
        if (!(z <= stored)) continue;
      }
      const float p0 = (1.0f - l1 - l2) * s.inv_w[0], p1 = l1 * s.inv_w[1], p2 = l2 * s.inv_w[2];
      const float norm = 1.0f / (p0 + p1 + p2);
      glm::vec3 b = s.swapped ? glm::vec3(p0, p2, p1) * norm : glm::vec3(p0, p1, p2) * norm;
      if constexpr (kMapped) b = to_input * b;
      // A callback returning bool may discard the fragment (false: no depth write).
      if constexpr (std::is_same_v<std::invoke_result_t<Fn&, const Fragment&>, bool>) {
        if (fn(Fragment{x, y, z, b}) && depth_write) stored = z;
      } else {
        fn(Fragment{x, y, z, b});
        if (depth_write) stored = z;
      }
    }
  }
}

template <bool kMapped, class Fn>
void scan(const Setup& s, Image<float>& depth, const RasterOptions& options, const glm::mat3& to_input, Fn& fn) {
  switch (options.depth_test) {
    case DepthTest::less: scan<kMapped, DepthTest::less>(s, depth, options.depth_write, to_input, fn); break;
    case DepthTest::less_equal:
      scan<kMapped, DepthTest::less_equal>(s, depth, options.depth_write, to_input, fn);
      break;
    case DepthTest::always: scan<kMapped, DepthTest::always>(s, depth, options.depth_write, to_input, fn); break;
  }
}

}  // namespace raster_detail

/// Rasterizes a triangle given in pixel space (no clipping: inv_w > 0, |pixel| < 2^20 assumed; larger
/// coordinates are reported as clipped). Calls fn(const Fragment&) for every covered pixel that passes
/// the depth test; fn may return bool, false discarding the fragment (no depth write).
/// @param depth  depth buffer; its size is the viewport
template <class Fn>
RasterOutcome rasterize_screen_triangle(const std::array<ScreenVertex, 3>& v, Image<float>& depth,
                                        const RasterOptions& options, Fn&& fn) {
  raster_detail::Setup setup;
  const RasterOutcome outcome = raster_detail::setup_triangle(v, depth.width, depth.height, options.cull, &setup);
  if (outcome == RasterOutcome::drawn) raster_detail::scan<false>(setup, depth, options, glm::mat3(1.0f), fn);
  return outcome;
}

/// Rasterizes a clip-space triangle (e.g. camera.view_projection() * vec4(p, 1)) into the viewport of
/// `depth` with the mapping of camera.h: culls by facing, clips against the near and far planes (and a
/// guard band far outside the viewport), then fills as rasterize_screen_triangle. Barycentric weights
/// always refer to the three input vertices.
template <class Fn>
RasterOutcome rasterize_triangle(const std::array<glm::vec4, 3>& clip, Image<float>& depth,
                                 const RasterOptions& options, Fn&& fn) {
  using namespace raster_detail;
  if (options.cull != CullMode::none && front_facing(clip) == (options.cull == CullMode::front))
    return RasterOutcome::culled;
  const unsigned c0 = outcode(clip[0]), c1 = outcode(clip[1]), c2 = outcode(clip[2]);
  if (c0 & c1 & c2 & kViewPlanes) return RasterOutcome::clipped;  // all outside one plane
  const int w = depth.width, h = depth.height;
  const unsigned planes = (c0 | c1 | c2) & kClipPlanes;
  if (planes == 0) {
    const std::array<ScreenVertex, 3> v = {to_screen(clip[0], w, h), to_screen(clip[1], w, h),
                                           to_screen(clip[2], w, h)};
    Setup setup;
    const RasterOutcome outcome = setup_triangle(v, w, h, CullMode::none, &setup);
    if (outcome == RasterOutcome::drawn) scan<false>(setup, depth, options, glm::mat3(1.0f), fn);
    return outcome;
  }
  ClippedPolygon polygon;
  if (!clip_triangle(clip, planes, &polygon)) return RasterOutcome::clipped;
  RasterOutcome result = RasterOutcome::clipped;
  const ScreenVertex first = to_screen(polygon.clip[0], w, h);
  for (int i = 1; i + 1 < polygon.count; ++i) {
    const std::array<ScreenVertex, 3> v = {first, to_screen(polygon.clip[i], w, h),
                                           to_screen(polygon.clip[i + 1], w, h)};
    Setup setup;
    const RasterOutcome outcome = setup_triangle(v, w, h, CullMode::none, &setup);
    if (outcome == RasterOutcome::degenerate && result == RasterOutcome::clipped) result = outcome;
    if (outcome != RasterOutcome::drawn) continue;
    result = RasterOutcome::drawn;
    const glm::mat3 to_input(polygon.barycentric[0], polygon.barycentric[i], polygon.barycentric[i + 1]);
    scan<true>(setup, depth, options, to_input, fn);
  }
  return result;
}

}  // namespace relievo
