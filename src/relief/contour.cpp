#include "relief/contour.h"

#include <cstdint>

namespace relievo {

std::vector<std::vector<glm::vec2>> contour_loops(const Image<float>& field) {
  // Pad by one outside node on every side so that loops close; zero counts as outside (and is nudged
  // below zero so that no crossing lands exactly on a node, which would let two loops share a point).
  const int w = field.width + 2, h = field.height + 2;
  std::vector<float> v(size_t(w) * size_t(h), -1.0f);
  for (int j = 0; j < field.height; ++j)
    for (int i = 0; i < field.width; ++i) {
      const float f = field(i, j);
      v[size_t(j + 1) * size_t(w) + size_t(i + 1)] = f > 0.0f ? f : (f < 0.0f ? f : -1e-20f);
    }
  const auto at = [&](int i, int j) { return v[size_t(j) * size_t(w) + size_t(i)]; };
  // Grid edge ids: horizontal edge (i,j)–(i+1,j) is 2·(j·w + i), vertical (i,j)–(i,j+1) is 2·(j·w + i) + 1.
  // Crossings get compact ids in order of discovery; `next` links a crossing to the one after it.
  std::vector<int32_t> crossing_of(size_t(w) * size_t(h) * 2, -1);
  std::vector<glm::vec2> point;
  std::vector<int32_t> next;
  const auto crossing = [&](int32_t edge, int i0, int j0, int i1, int j1) {
    int32_t& id = crossing_of[size_t(edge)];
    if (id < 0) {
      const float a = at(i0, j0), b = at(i1, j1);
      const float t = a / (a - b);
      id = int32_t(point.size());
      point.push_back(
          glm::vec2(float(i0) + t * float(i1 - i0) - 1.0f, float(j0) + t * float(j1 - j0) - 1.0f));
      next.push_back(-1);
    }
    return id;
  };
  for (int j = 0; j + 1 < h; ++j) {
    for (int i = 0; i + 1 < w; ++i) {
      // Corners counter-clockwise in the (i, j) plane: c0 (i,j), c1 (i+1,j), c2 (i+1,j+1), c3 (i,j+1);
      // edge k joins corner k to corner k+1.
      const float c[4] = {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)};
      const bool in[4] = {c[0] > 0.0f, c[1] > 0.0f, c[2] > 0.0f, c[3] > 0.0f};
      const int mask = int(in[0]) | int(in[1]) << 1 | int(in[2]) << 2 | int(in[3]) << 3;
      if (mask == 0 || mask == 15) continue;
      const int32_t base = 2 * (j * w + i);
      const int32_t edge_id[4] = {base, 2 * (j * w + i + 1) + 1, 2 * ((j + 1) * w + i), base + 1};
      int32_t ids[4] = {-1, -1, -1, -1};
      const int ci[4][2] = {{i, j}, {i + 1, j}, {i + 1, j + 1}, {i, j + 1}};
      for (int k = 0; k < 4; ++k) {
        const int k1 = (k + 1) & 3;
        if (in[k] != in[k1]) ids[k] = crossing(edge_id[k], ci[k][0], ci[k][1], ci[k1][0], ci[k1][1]);
      }
      // Along the square's boundary (counter-clockwise) the inside is entered on edge k when corner k is
      // outside and corner k+1 inside, and left when the reverse. The contour segment from an exit to an
      // entry keeps the inside on its left.
      const auto exits = [&](int k) { return in[k] && !in[(k + 1) & 3]; };
      if (mask == 5 || mask == 10) {
        const bool joined = (c[0] + c[1] + c[2] + c[3]) > 0.0f;
        for (int k = 0; k < 4; ++k) {
          if (!exits(k)) continue;
          const int entry = joined ? (k + 1) & 3 : (k + 3) & 3;
          next[size_t(ids[k])] = ids[entry];
        }
      } else {
        int exit_k = -1, entry_k = -1;
        for (int k = 0; k < 4; ++k) {
          if (ids[k] < 0) continue;
          (exits(k) ? exit_k : entry_k) = k;
        }
        next[size_t(ids[exit_k])] = ids[entry_k];
      }
    }
  }
  std::vector<std::vector<glm::vec2>> loops;
  std::vector<uint8_t> seen(next.size(), 0);
  for (size_t start = 0; start < next.size(); ++start) {
    if (seen[start]) continue;
    std::vector<glm::vec2> loop;
    for (int32_t e = int32_t(start); e >= 0 && !seen[size_t(e)]; e = next[size_t(e)]) {
      seen[size_t(e)] = 1;
      loop.push_back(point[size_t(e)]);
    }
    loops.push_back(std::move(loop));
  }
  return loops;
}

}  // namespace relievo
