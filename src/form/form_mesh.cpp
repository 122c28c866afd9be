#include "form/form_mesh.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

#include "core/error.h"

namespace relievo {
namespace {

// The node grid and the quadtree over it. Cell (x, y) spans nodes (x, y)…(x + 1, y + 1); y runs down.
class Quadtree {
 public:
  Quadtree(const Image<float>& height, float aspect, const FormMeshParams& params)
      : block_(params.block), tolerance_(params.tolerance) {
    const int across = (height.width + block_ - 1) / block_;
    const int down = std::max(1, int(std::ceil(double(height.height) / double(block_) - 1e-9)));
    nx_ = across * block_;
    ny_ = down * block_;
    dx_ = 1.0f / float(nx_);
    dy_ = aspect / float(ny_);
    aspect_ = aspect;
    node_.resize(size_t(nx_ + 1) * size_t(ny_ + 1));
    const float px = float(height.width) * dx_, py = float(height.width) * dy_;  // field pixels per node
    for (int y = 0; y <= ny_; ++y)
      for (int x = 0; x <= nx_; ++x)
        node_[index(x, y)] = sample_bilinear(height, {float(x) * px, float(y) * py});
    size_.assign(size_t(nx_) * size_t(ny_), 0);
    for (int y = 0; y < ny_; y += block_)
      for (int x = 0; x < nx_; x += block_) refine(x, y, block_);
  }

  // Splits leaves until no leaf borders a leaf less than half its size.
  void balance() {
    for (bool changed = true; changed;) {
      changed = false;
      for (int y = 0; y < ny_; ++y)
        for (int x = 0; x < nx_; ++x) {
          const int s = leaf_size(x, y);
          if (s < 4 || x % s != 0 || y % s != 0 || !too_coarse(x, y, s)) continue;
          mark(x, y, s / 2, s);
          changed = true;
        }
    }
  }

  FormMesh triangulate(const Image<float>& height) const;
  float max_error() const { return max_error_; }

 private:
  size_t index(int x, int y) const { return size_t(y) * size_t(nx_ + 1) + size_t(x); }
  int leaf_size(int x, int y) const { return size_[size_t(y) * size_t(nx_) + size_t(x)]; }
  float node(int x, int y) const { return node_[index(x, y)]; }

  // Largest deviation of the nodes in cell (x0, y0, s) from its fan of four triangles around the centre.
  float fan_error(int x0, int y0, int s, float stop) const {
    const float a = node(x0, y0), b = node(x0 + s, y0), d = node(x0, y0 + s), e = node(x0 + s, y0 + s);
    const float c = node(x0 + s / 2, y0 + s / 2);
    float worst = 0.0f;
    for (int j = 0; j <= s; ++j)
      for (int i = 0; i <= s; ++i) {
        const float u = float(i) / float(s), v = float(j) / float(s);
        float fit;
        if (v <= u && v <= 1.0f - u) {
          fit = 2.0f * v * c + (1.0f - u - v) * a + (u - v) * b;  // upper triangle (a, b, centre)
        } else if (v >= u && v >= 1.0f - u) {
          fit = 2.0f * (1.0f - v) * c + (v - u) * d + (u + v - 1.0f) * e;
        } else if (u <= v) {
          fit = 2.0f * u * c + (1.0f - v - u) * a + (v - u) * d;
        } else {
          fit = 2.0f * (1.0f - u) * c + (u - v) * b + (u + v - 1.0f) * e;
        }
        worst = std::max(worst, std::abs(node(x0 + i, y0 + j) - fit));
        if (worst > stop) return worst;
      }
    return worst;
  }

  void mark(int x0, int y0, int s, int extent) {
    for (int y = y0; y < std::min(y0 + extent, ny_); ++y)
      std::fill_n(size_.begin() + ptrdiff_t(size_t(y) * size_t(nx_) + size_t(x0)), extent, uint16_t(s));
  }

  void refine(int x0, int y0, int s) {
    if (s > 1) {
      const float error = fan_error(x0, y0, s, tolerance_);
      if (error > tolerance_) {
        const int h = s / 2;
        refine(x0, y0, h);
        refine(x0 + h, y0, h);
        refine(x0, y0 + h, h);
        refine(x0 + h, y0 + h, h);
        return;
      }
      max_error_ = std::max(max_error_, error);
    }
    mark(x0, y0, s, s);
  }

  // Whether a neighbour cell across a side of leaf (x0, y0, s) is a leaf smaller than s / 2.
  bool too_coarse(int x0, int y0, int s) const {
    for (int k = 0; k < s; ++k) {
      if (y0 > 0 && leaf_size(x0 + k, y0 - 1) < s / 2) return true;
      if (y0 + s < ny_ && leaf_size(x0 + k, y0 + s) < s / 2) return true;
      if (x0 > 0 && leaf_size(x0 - 1, y0 + k) < s / 2) return true;
      if (x0 + s < nx_ && leaf_size(x0 + s, y0 + k) < s / 2) return true;
    }
    return false;
  }

  int block_;
  float tolerance_;
  int nx_ = 0, ny_ = 0;
  float dx_ = 0.0f, dy_ = 0.0f, aspect_ = 0.0f;
  std::vector<float> node_;
  std::vector<uint16_t> size_;  ///< per cell: the size of the leaf holding it
  float max_error_ = 0.0f;
};

// Adds vertices on demand, one per grid node.
class VertexTable {
 public:
  VertexTable(size_t nodes, FormMesh* mesh) : id_(nodes, UINT32_MAX), mesh_(mesh) {}
  template <class Make>
  uint32_t get(size_t node, Make&& make) {
    if (id_[node] == UINT32_MAX) {
      id_[node] = uint32_t(mesh_->positions.size());
      make();
    }
    return id_[node];
  }

 private:
  std::vector<uint32_t> id_;
  FormMesh* mesh_;
};

FormMesh Quadtree::triangulate(const Image<float>& height) const {
  FormMesh mesh;
  VertexTable table(node_.size(), &mesh);
  const float scale = float(height.width);  // field pixels per relief unit
  const auto vertex = [&](int x, int y) {
    return table.get(index(x, y), [&] {
      const glm::vec2 xy(float(x) * dx_, aspect_ - float(y) * dy_);
      const glm::vec2 p(xy.x * scale, (aspect_ - xy.y) * scale);
      const float step = 1.0f / scale;
      const float hx =
          (sample_bilinear(height, p + glm::vec2(1, 0)) - sample_bilinear(height, p - glm::vec2(1, 0)));
      const float hy =
          (sample_bilinear(height, p - glm::vec2(0, 1)) - sample_bilinear(height, p + glm::vec2(0, 1)));
      mesh.positions.push_back({xy, node(x, y)});
      mesh.normals.push_back(glm::normalize(glm::vec3(-hx / (2.0f * step), -hy / (2.0f * step), 1.0f)));
    });
  };
  std::vector<uint32_t> ring;
  for (int y0 = 0; y0 < ny_; ++y0)
    for (int x0 = 0; x0 < nx_; ++x0) {
      const int s = leaf_size(x0, y0);
      if (x0 % s != 0 || y0 % s != 0) continue;
      ++mesh.leaves;
      if (s == 1) {
        const uint32_t tl = vertex(x0, y0), tr = vertex(x0 + 1, y0), bl = vertex(x0, y0 + 1),
                       br = vertex(x0 + 1, y0 + 1);
        mesh.triangles.push_back({tl, bl, br});
        mesh.triangles.push_back({tl, br, tr});
        continue;
      }
      // The boundary counter-clockwise in relief space (y up): down the left side, along the bottom, up
      // the right side, back along the top; a side's midpoint where the leaf across it is smaller.
      const int h = s / 2;
      ring.clear();
      ring.push_back(vertex(x0, y0));
      if (x0 > 0 && leaf_size(x0 - 1, y0) < s) ring.push_back(vertex(x0, y0 + h));
      ring.push_back(vertex(x0, y0 + s));
      if (y0 + s < ny_ && leaf_size(x0, y0 + s) < s) ring.push_back(vertex(x0 + h, y0 + s));
      ring.push_back(vertex(x0 + s, y0 + s));
      if (x0 + s < nx_ && leaf_size(x0 + s, y0) < s) ring.push_back(vertex(x0 + s, y0 + h));
      ring.push_back(vertex(x0 + s, y0));
      if (y0 > 0 && leaf_size(x0, y0 - 1) < s) ring.push_back(vertex(x0 + h, y0));
      const uint32_t centre = vertex(x0 + h, y0 + h);
      for (size_t k = 0; k < ring.size(); ++k)
        mesh.triangles.push_back({centre, ring[k], ring[(k + 1) % ring.size()]});
    }
  mesh.max_error = max_error_;
  return mesh;
}

}  // namespace

FormMesh form_mesh(const Image<float>& height, float aspect, const FormMeshParams& params) {
  if (height.empty() || !(aspect > 0.0f) || !std::isfinite(aspect))
    throw InputError("form mesh", "empty height field or non-positive aspect");
  if (!(params.tolerance > 0.0f) || !std::isfinite(params.tolerance))
    throw InputError("form mesh",
                     "tolerance must be finite and > 0, got " + std::to_string(params.tolerance));
  if (params.block < 1 || params.block > 4096 || (params.block & (params.block - 1)) != 0)
    throw InputError("form mesh",
                     "block must be a power of two in [1, 4096], got " + std::to_string(params.block));
  Quadtree tree(height, aspect, params);
  tree.balance();
  return tree.triangulate(height);
}

}  // namespace relievo
