#include "penink/planar_edges.h"

#include <algorithm>
#include <cmath>

#include "core/parallel.h"

namespace relievo {

namespace {

constexpr uint8_t kBetweenObjects = 1, kOrientation = 2, kDepth = 3;
constexpr int kRowBands = 16;  // work items of the classification (any split gives the same edges)

struct PixelLayers {
  const Image<int32_t>& object;
  const Image<float>& depth;
  const Image<uint8_t>* back;
  int w, h;

  bool back_at(int x, int y) const { return back && (*back)(x, y) != 0; }
  // The one-sided depth step from (x, y) to its neighbour (x + dx, y + dy) when that shows the same
  // region kind (object and orientation); negative when there is none.
  float step(int x, int y, int dx, int dy) const {
    const int u = x + dx, v = y + dy;
    if (u < 0 || v < 0 || u >= w || v >= h) return -1.0f;
    if (object(u, v) != object(x, y) || back_at(u, v) != back_at(x, y)) return -1.0f;
    return std::abs(depth(u, v) - depth(x, y));
  }
};

// The type of the boundary between pixel a = (x, y) and b = (x + dx, y + dy).
uint8_t classify(const PixelLayers& p, const PlanarEdgeParams& params, int x, int y, int dx, int dy) {
  const int u = x + dx, v = y + dy;
  const int32_t a = p.object(x, y), b = p.object(u, v);
  if (a < 0 && b < 0) return 0;
  if (a < 0 || b < 0) return kOrientation;
  if (a != b) return kBetweenObjects;
  if (p.back_at(x, y) != p.back_at(u, v)) return kOrientation;
  const float da = p.depth(x, y), db = p.depth(u, v);
  // A continuous surface steps about as far between the two as beside them: the jump must exceed the
  // smaller one-sided step (the occluded side's, at an occlusion) by the allowance, plus a relative margin.
  const float before = p.step(x, y, -dx, -dy), after = p.step(u, v, dx, dy);
  float slope = 0.0f;
  if (before >= 0.0f && after >= 0.0f)
    slope = std::min(before, after);
  else
    slope = std::max(before, after);  // the one there is, or none (both negative → 0 below)
  slope = std::max(slope, 0.0f);
  const float jump = std::abs(da - db);
  return jump > params.depth_jump * std::min(da, db) + params.slope_allowance * slope ? kDepth : 0;
}

}  // namespace

PlanarEdges classify_edges(const Image<int32_t>& object_id, const Image<float>& depth,
                           const Image<uint8_t>* back_facing, const PlanarEdgeParams& params) {
  const int w = object_id.width, h = object_id.height;
  PlanarEdges edges;
  edges.horizontal.reset(w, h + 1, 0);
  edges.vertical.reset(w + 1, h, 0);
  const PixelLayers layers{object_id, depth, back_facing, w, h};
  const int bands = std::max(1, std::min(kRowBands, h));
  parallel_for(size_t(bands), 0, [&](size_t band) {
    const int y0 = int(band) * h / bands, y1 = int(band + 1) * h / bands;
    for (int y = y0; y < y1; ++y) {
      if (y > 0)
        for (int x = 0; x < w; ++x) edges.horizontal(x, y) = classify(layers, params, x, y - 1, 0, 1);
      for (int x = 1; x < w; ++x) edges.vertical(x, y) = classify(layers, params, x - 1, y, 1, 0);
    }
  });
  return edges;
}

namespace {

// Walks the edges of one type through corners where exactly two of them meet.
class ChainWalker {
 public:
  ChainWalker(const PlanarEdges& edges, uint8_t type)
      : edges_(edges),
        type_(type),
        w_(edges.horizontal.width),
        h_(edges.vertical.height),
        visited_h_(w_, h_ + 1, 0),
        visited_v_(w_ + 1, h_, 0) {}

  // Edge `dir` at corner c (0 right, 1 down, 2 left, 3 up): whether it exists with this type and is unvisited.
  bool open(glm::ivec2 c, int dir) const {
    switch (dir) {
      case 0: return c.x < w_ && edges_.horizontal(c.x, c.y) == type_ && !visited_h_(c.x, c.y);
      case 1: return c.y < h_ && edges_.vertical(c.x, c.y) == type_ && !visited_v_(c.x, c.y);
      case 2: return c.x > 0 && edges_.horizontal(c.x - 1, c.y) == type_ && !visited_h_(c.x - 1, c.y);
      default: return c.y > 0 && edges_.vertical(c.x, c.y - 1) == type_ && !visited_v_(c.x, c.y - 1);
    }
  }
  int degree(glm::ivec2 c) const {
    int n = 0;
    if (c.x < w_ && edges_.horizontal(c.x, c.y) == type_) ++n;
    if (c.y < h_ && edges_.vertical(c.x, c.y) == type_) ++n;
    if (c.x > 0 && edges_.horizontal(c.x - 1, c.y) == type_) ++n;
    if (c.y > 0 && edges_.vertical(c.x, c.y - 1) == type_) ++n;
    return n;
  }
  // Marks edge `dir` at c visited and returns the corner at its other end.
  glm::ivec2 take(glm::ivec2 c, int dir) {
    switch (dir) {
      case 0: visited_h_(c.x, c.y) = 1; return {c.x + 1, c.y};
      case 1: visited_v_(c.x, c.y) = 1; return {c.x, c.y + 1};
      case 2: visited_h_(c.x - 1, c.y) = 1; return {c.x - 1, c.y};
      default: visited_v_(c.x, c.y - 1) = 1; return {c.x, c.y - 1};
    }
  }
  PixelChain walk(glm::ivec2 start, int dir) {
    PixelChain chain;
    chain.corners.push_back(start);
    glm::ivec2 c = start;
    for (;;) {
      c = take(c, dir);
      chain.corners.push_back(c);
      if (c == start) {
        chain.closed = degree(c) == 2;
        break;
      }
      if (degree(c) != 2) break;
      dir = -1;
      for (int d = 0; d < 4 && dir < 0; ++d)
        if (open(c, d)) dir = d;
      if (dir < 0) break;
    }
    return chain;
  }
  std::vector<PixelChain> chains() {
    std::vector<PixelChain> result;
    for (int y = 0; y <= h_; ++y)
      for (int x = 0; x <= w_; ++x) {
        const glm::ivec2 c(x, y);
        const int n = degree(c);
        if (n == 0 || n == 2) continue;
        for (int d = 0; d < 4; ++d)
          if (open(c, d)) result.push_back(walk(c, d));
      }
    // What is left are loops through corners of degree 2; every loop has a horizontal edge.
    for (int y = 0; y <= h_; ++y)
      for (int x = 0; x < w_; ++x)
        if (open({x, y}, 0)) result.push_back(walk({x, y}, 0));
    return result;
  }

 private:
  const PlanarEdges& edges_;
  uint8_t type_;
  int w_, h_;
  Image<uint8_t> visited_h_, visited_v_;
};

}  // namespace

std::vector<PixelChain> link_edges(const PlanarEdges& edges, uint8_t type) {
  return ChainWalker(edges, type).chains();
}

}  // namespace relievo
