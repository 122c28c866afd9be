// planar_edges: the edges of the planar map read off a G-buffer, on the pixel boundaries, by type (o1–o3
// of outlines.h), and their linking into chains of pixel corners.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "core/image.h"

namespace relievo {

/// The typed pixel boundaries of a W×H canvas (0 = no edge, else an EdgeType value). Corner (x, y) is the
/// top-left corner of pixel (x, y); edges on the canvas border are never set (the picture ends there).
struct PlanarEdges {
  Image<uint8_t>
      horizontal;  ///< W × (H + 1): corner (x, y) to (x + 1, y), between pixels (x, y - 1) and (x, y)
  Image<uint8_t>
      vertical;  ///< (W + 1) × H: corner (x, y) to (x, y + 1), between pixels (x - 1, y) and (x, y)
};

struct PlanarEdgeParams {
  float depth_jump = 0.01f;      ///< see InkOutlineParams::depth_jump
  float slope_allowance = 2.5f;  ///< see InkOutlineParams::slope_allowance
  float crease_cosine = -2.0f;   ///< neighbours of one region whose normals' dot product is below this meet
                                 ///< at a crease (o4); below -1: none
};

/// The G-buffer layers the edges are read from (all W×H).
struct PlanarLayers {
  const Image<int32_t>& object_id;    ///< kBackground (< 0) where nothing is drawn
  const Image<float>& depth;          ///< view depth
  const Image<glm::vec3>& normal;     ///< unit normals
  const Image<uint8_t>* back_facing;  ///< 1 where the pixel shows a back face; nullptr: all front faces
};

/// Types every pixel boundary: o1 between objects, o2 between covered and background or front and back
/// faces, o3 a depth jump within one object and orientation, o4 a crease of the shaded surface (normals
/// apart by more than the crease angle without a depth jump: where parts of one mesh meet or cross
/// without a shared crease edge).
PlanarEdges classify_edges(const PlanarLayers& layers, const PlanarEdgeParams& params);

/// A chain of pixel corners joined by unit edges of one type.
struct PixelChain {
  std::vector<glm::ivec2> corners;  ///< consecutive corners, one unit apart; a closed chain repeats its first
  bool closed = false;
};

/// The edges of one type linked into chains: open chains run between corners where the number of edges
/// of that type is not 2 (ends and junctions), the rest are closed loops. Scan order, deterministic.
std::vector<PixelChain> link_edges(const PlanarEdges& edges, uint8_t type);

}  // namespace relievo
