// tile_order: a drawing order of triangles that visits the screen coherently. Meshes often list faces in
// no spatial order (the Stanford bunny's are shuffled); rasterizing them in screen-tile order keeps the
// frame buffer and vertex data in cache.
#pragma once

#include <glm/glm.hpp>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace relievo {

/// Sorts triangles by the Morton code of the screen tile holding their first corner (a counting sort, so
/// the order is deterministic and stable), dropping back faces on request. Keeps its buffers between
/// calls, so sorting again allocates nothing.
class ScreenTileOrder {
 public:
  /// @param triangles        #F vertex indices
  /// @param clip             #V clip-space positions (camera.h conventions)
  /// @param width, height    viewport, pixels
  /// @param keep_back_faces  false: faces that are not counter-clockwise in NDC are left out
  /// @return the indices of the faces to draw, in drawing order; valid until the next call
  const std::vector<uint32_t>& sort(const std::vector<glm::uvec3>& triangles, const std::vector<glm::vec4>& clip,
                                    int width, int height, bool keep_back_faces);
  /// The vertex indices of the faces of the last sort, in drawing order (parallel to its result), so a
  /// renderer reads them sequentially.
  const std::vector<glm::uvec3>& sorted_triangles() const { return sorted_; }
  /// Back faces left out by the last sort.
  size_t culled() const { return culled_; }

 private:
  std::vector<uint32_t> key_, count_, order_;
  std::vector<glm::uvec3> sorted_;
  size_t culled_ = 0;
};

}  // namespace relievo
