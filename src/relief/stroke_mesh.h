// StrokeMesh: one inflated volumetric stroke in relief space — x right, y up, canvas width = 1, z up.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "relief/bristles.h"
#include "relief/footprint.h"

namespace relievo {

struct StrokeMesh {
  std::vector<glm::vec3> positions;   ///< #V relief-space positions; boundary vertices at z = 0
  std::vector<glm::vec3> normals;     ///< #V unit normals (angle-weighted)
  std::vector<glm::vec3> colors;      ///< #V linear RGB
  std::vector<glm::uvec3> triangles;  ///< #F counter-clockwise seen from +z
  std::vector<uint8_t> boundary;      ///< #V 1 on the outline
  std::vector<uint8_t> spine;         ///< #V 1 on the spine
  uint32_t group = 0;                 ///< index of the group it was made from
  float weight = 0.0f;                ///< painter's order key (heavier = painted first, outermost)
  int32_t layer = 0;                  ///< depth layer, the first painter's order key (lower = farther = first)
  /// Brush marks (see bristles.h), applied where the mesh is laid on the canvas: the group's stroke
  /// footprints in relief space and, per vertex, the index of the footprint under it. Empty = no marks.
  std::vector<Footprint> footprints;
  std::vector<uint8_t> footprint_of;  ///< #V or empty
  BrushMarks marks;
};

}  // namespace relievo
