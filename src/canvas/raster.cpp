#include "canvas/raster.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace relievo {

ScreenVertex to_screen(const glm::vec4& clip, int width, int height) {
  const float inv_w = 1.0f / clip.w;
  ScreenVertex v;
  v.pixel = {(clip.x * inv_w * 0.5f + 0.5f) * float(width), (0.5f - clip.y * inv_w * 0.5f) * float(height)};
  v.depth = clip.z * inv_w * 0.5f + 0.5f;
  v.inv_w = inv_w;
  return v;
}

namespace raster_detail {

namespace {

constexpr int64_t kOne = int64_t(1) << kSubpixelBits;  // one pixel in fixed point
constexpr int64_t kHalf = kOne / 2;
constexpr float kMaxCoordinate = float(1 << 20);  // keeps edge products far inside int64

int64_t floor_shift(int64_t value) {
  return value >> kSubpixelBits;
}  // arithmetic: floor(value / kOne)

// Rounds to the nearest sub-pixel step (|pixel| < kMaxCoordinate): shifting to positive values first makes
// the truncating conversion a floor, which compiles to one instruction, unlike llround.
int64_t to_fixed(float pixel) {
  constexpr double kOffset = double(kMaxCoordinate) * double(kOne);
  return int64_t(double(pixel) * double(kOne) + (kOffset + 0.5)) - int64_t(kOffset);
}

}  // namespace

RasterOutcome setup_triangle(const std::array<ScreenVertex, 3>& input, int width, int height, CullMode cull,
                             Setup* s) {
  int64_t X[3], Y[3];
  for (int i = 0; i < 3; ++i) {
    const glm::vec2 p = input[i].pixel;
    if (!(std::abs(p.x) < kMaxCoordinate && std::abs(p.y) < kMaxCoordinate)) return RasterOutcome::clipped;
    X[i] = to_fixed(p.x);
    Y[i] = to_fixed(p.y);
  }
  int64_t area = (X[1] - X[0]) * (Y[2] - Y[0]) - (Y[1] - Y[0]) * (X[2] - X[0]);
  if (area == 0) return RasterOutcome::degenerate;
  // Pixel space has y down, so counter-clockwise in NDC (front) is a negative area here.
  s->front = area < 0;
  if ((cull == CullMode::back && !s->front) || (cull == CullMode::front && s->front))
    return RasterOutcome::culled;
  int order[3] = {0, 1, 2};
  s->swapped = area < 0;
  if (s->swapped) {
    std::swap(order[1], order[2]);
    std::swap(X[1], X[2]);
    std::swap(Y[1], Y[2]);
    area = -area;
  }
  const int64_t min_x = std::min({X[0], X[1], X[2]}), max_x = std::max({X[0], X[1], X[2]});
  const int64_t min_y = std::min({Y[0], Y[1], Y[2]}), max_y = std::max({Y[0], Y[1], Y[2]});
  // Pixels whose centre i * kOne + kHalf lies in [min, max].
  const int64_t x0 = -floor_shift(kHalf - min_x), x1 = floor_shift(max_x - kHalf);
  const int64_t y0 = -floor_shift(kHalf - min_y), y1 = floor_shift(max_y - kHalf);
  s->x0 = int(std::max<int64_t>(0, x0));
  s->x1 = int(std::min<int64_t>(width - 1, x1));
  s->y0 = int(std::max<int64_t>(0, y0));
  s->y1 = int(std::min<int64_t>(height - 1, y1));
  if (s->x0 > s->x1 || s->y0 > s->y1) {
    // A sliver between pixel centres is drawn (covering nothing); one beyond the viewport is clipped.
    const bool inside = max_x > 0 && min_x < width * kOne && max_y > 0 && min_y < height * kOne;
    return (x0 > x1 || y0 > y1) && inside ? RasterOutcome::drawn : RasterOutcome::clipped;
  }

  const int64_t px = int64_t(s->x0) * kOne + kHalf, py = int64_t(s->y0) * kOne + kHalf;
  // Edge k is opposite vertex k, so its value is proportional to barycentric weight k.
  const int from[3] = {1, 2, 0}, to[3] = {2, 0, 1};
  for (int k = 0; k < 3; ++k) {
    const int a = from[k], b = to[k];
    const int64_t dx = X[b] - X[a], dy = Y[b] - Y[a];
    // With this orientation (positive area, y down) a top edge runs in +x, a left edge in -y.
    const bool top_left = dy < 0 || (dy == 0 && dx > 0);
    s->edge[k] = dx * (py - Y[a]) - dy * (px - X[a]) - (top_left ? 0 : 1);
    s->step_x[k] = -dy * kOne;
    s->step_y[k] = dx * kOne;
  }
  s->inv_area = float(1.0 / double(area));
  s->depth0 = input[order[0]].depth;
  s->depth_d1 = input[order[1]].depth - s->depth0;
  s->depth_d2 = input[order[2]].depth - s->depth0;
  for (int i = 0; i < 3; ++i) s->inv_w[i] = input[order[i]].inv_w;
  return RasterOutcome::drawn;
}

bool front_facing(const std::array<glm::vec4, 3>& c) {
  // det[(x, y, w)_i] has the sign of the NDC area times w0 w1 w2, i.e. the facing, behind the eye too.
  const glm::vec3 a(c[0].x, c[0].y, c[0].w), b(c[1].x, c[1].y, c[1].w), d(c[2].x, c[2].y, c[2].w);
  return glm::dot(a, glm::cross(b, d)) > 0.0f;
}

namespace {

constexpr int kPlanes = 6;
constexpr unsigned kPlaneBit[kPlanes] = {1u << 0, 1u << 1, 1u << 6,
                                         1u << 7, 1u << 8, 1u << 9};  // see outcode

float plane_distance(int plane, const glm::vec4& c) {
  const float guard = kGuardBand;
  switch (plane) {
    case 0:
      return c.z + c.w;  // near
    case 1:
      return c.w - c.z;  // far
    case 2:
      return guard * c.w - c.x;
    case 3:
      return guard * c.w + c.x;
    case 4:
      return guard * c.w - c.y;
    default:
      return guard * c.w + c.y;
  }
}

}  // namespace

bool clip_triangle(const std::array<glm::vec4, 3>& clip, unsigned planes, ClippedPolygon* polygon) {
  polygon->count = 3;
  for (int i = 0; i < 3; ++i) {
    polygon->clip[i] = clip[i];
    polygon->barycentric[i] = glm::vec3(0.0f);
    polygon->barycentric[i][i] = 1.0f;
  }
  ClippedPolygon next;
  for (int plane = 0; plane < kPlanes; ++plane) {
    if (!(planes & kPlaneBit[plane])) continue;
    next.count = 0;
    for (int i = 0; i < polygon->count; ++i) {
      const int j = (i + 1) % polygon->count;
      const glm::vec4 &a = polygon->clip[i], &b = polygon->clip[j];
      const float da = plane_distance(plane, a), db = plane_distance(plane, b);
      const bool a_in = da >= 0.0f, b_in = db >= 0.0f;
      if (a_in) {
        next.clip[next.count] = a;
        next.barycentric[next.count++] = polygon->barycentric[i];
      }
      if (a_in != b_in) {
        // Interpolate from the inside end so both triangles sharing this edge get the same point.
        const int in = a_in ? i : j, out = a_in ? j : i;
        const float d_in = a_in ? da : db, d_out = a_in ? db : da;
        const float t = d_in / (d_in - d_out);
        next.clip[next.count] = polygon->clip[in] + t * (polygon->clip[out] - polygon->clip[in]);
        next.barycentric[next.count++] =
            polygon->barycentric[in] + t * (polygon->barycentric[out] - polygon->barycentric[in]);
      }
    }
    *polygon = next;
    if (polygon->count < 3) return false;
  }
  return true;
}

}  // namespace raster_detail

}  // namespace relievo
