#include "penink/planar_edges.h"

#include <algorithm>
#include <cmath>

#include "core/parallel.h"

namespace relievo {

namespace {

constexpr uint8_t kBetweenObjects = 1, kOrientation = 2, kDepth = 3, kCrease = 4;
constexpr int kRowBands = 16;  // work items of the classification (any split gives the same edges)

struct PixelLayers {
  const Image<int32_t>& object;
  const Image<float>& depth;
  const Image<glm::vec3>& normal;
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
  if (jump > params.depth_jump * std::min(da, db) + params.slope_allowance * slope) return kDepth;
  return glm::dot(p.normal(x, y), p.normal(u, v)) < params.crease_cosine ? kCrease : 0;
}

}  // namespace

PlanarEdges classify_edges(const PlanarLayers& planar, const PlanarEdgeParams& params) {
  const int w = planar.object_id.width, h = planar.object_id.height;
  PlanarEdges edges;
  edges.horizontal.reset(w, h + 1, 0);
  edges.vertical.reset(w + 1, h, 0);
  const PixelLayers layers{planar.object_id, planar.depth, planar.normal, planar.back_facing, w, h};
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

// Walks the edges of one type through corners where exactly two of them meet. The edges of one type are
// few against the canvas's pixels: they are listed once, sorted, and their visits kept beside the list.
class ChainWalker {
 public:
  ChainWalker(const PlanarEdges& edges, uint8_t type)
      : edges_(edges), type_(type), w_(edges.horizontal.width), h_(edges.vertical.height) {
    for (int y = 0; y <= h_; ++y) {
      const uint8_t* row = &edges.horizontal.pixels[edges.horizontal.index(0, y)];
      for (int x = 0; x < w_; ++x)
        if (row[x] == type) keys_.push_back(key(true, x, y));
      if (y == h_) break;
      const uint8_t* column_row = &edges.vertical.pixels[edges.vertical.index(0, y)];
      for (int x = 0; x <= w_; ++x)
        if (column_row[x] == type) keys_.push_back(key(false, x, y));
    }
    std::sort(keys_.begin(), keys_.end());
    visited_.assign(keys_.size(), 0);
  }

  std::vector<PixelChain> chains() {
    std::vector<PixelChain> result;
    // Corners of the edges in scan order; open chains start where the degree is not 2.
    std::vector<uint64_t> corners;
    corners.reserve(2 * keys_.size());
    for (uint64_t k : keys_) {
      const glm::ivec2 c = corner_of(k);
      corners.push_back(corner_key(c));
      corners.push_back(corner_key(is_horizontal(k) ? c + glm::ivec2(1, 0) : c + glm::ivec2(0, 1)));
    }
    std::sort(corners.begin(), corners.end());
    corners.erase(std::unique(corners.begin(), corners.end()), corners.end());
    for (uint64_t ck : corners) {
      const glm::ivec2 c(int(ck % uint64_t(w_ + 1)), int(ck / uint64_t(w_ + 1)));
      if (degree(c) == 2) continue;
      for (int d = 0; d < 4; ++d)
        if (open(c, d)) result.push_back(walk(c, d));
    }
    // What is left are loops through corners of degree 2; every loop has a horizontal edge.
    for (size_t i = 0; i < keys_.size(); ++i)
      if (!visited_[i] && is_horizontal(keys_[i])) result.push_back(walk(corner_of(keys_[i]), 0));
    return result;
  }

 private:
  // Edge keys sort in scan order of their first corner, horizontal before vertical.
  uint64_t key(bool horizontal, int x, int y) const {
    return (uint64_t(y) * uint64_t(w_ + 1) + uint64_t(x)) * 2 + (horizontal ? 0 : 1);
  }
  static bool is_horizontal(uint64_t k) { return (k & 1) == 0; }
  glm::ivec2 corner_of(uint64_t k) const {
    const uint64_t c = k / 2;
    return {int(c % uint64_t(w_ + 1)), int(c / uint64_t(w_ + 1))};
  }
  uint64_t corner_key(glm::ivec2 c) const { return uint64_t(c.y) * uint64_t(w_ + 1) + uint64_t(c.x); }
  char& visited(uint64_t k) {
    return visited_[size_t(std::lower_bound(keys_.begin(), keys_.end(), k) - keys_.begin())];
  }

  // Edge `dir` at corner c (0 right, 1 down, 2 left, 3 up): its key, or none when it has another type.
  bool edge_at(glm::ivec2 c, int dir, uint64_t* k) const {
    switch (dir) {
      case 0:
        *k = key(true, c.x, c.y);
        return c.x < w_ && edges_.horizontal(c.x, c.y) == type_;
      case 1:
        *k = key(false, c.x, c.y);
        return c.y < h_ && edges_.vertical(c.x, c.y) == type_;
      case 2:
        *k = key(true, c.x - 1, c.y);
        return c.x > 0 && edges_.horizontal(c.x - 1, c.y) == type_;
      default:
        *k = key(false, c.x, c.y - 1);
        return c.y > 0 && edges_.vertical(c.x, c.y - 1) == type_;
    }
  }
  bool open(glm::ivec2 c, int dir) {
    uint64_t k = 0;
    return edge_at(c, dir, &k) && !visited(k);
  }
  int degree(glm::ivec2 c) const {
    int n = 0;
    uint64_t k = 0;
    for (int d = 0; d < 4; ++d) n += edge_at(c, d, &k);
    return n;
  }
  PixelChain walk(glm::ivec2 start, int dir) {
    static constexpr glm::ivec2 kStep[4] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
    PixelChain chain;
    chain.corners.push_back(start);
    glm::ivec2 c = start;
    for (;;) {
      uint64_t k = 0;
      edge_at(c, dir, &k);
      visited(k) = 1;
      c += kStep[dir];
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

  const PlanarEdges& edges_;
  uint8_t type_;
  int w_, h_;
  std::vector<uint64_t> keys_;
  std::vector<char> visited_;
};

}  // namespace

std::vector<PixelChain> link_edges(const PlanarEdges& edges, uint8_t type) {
  return ChainWalker(edges, type).chains();
}

}  // namespace relievo
