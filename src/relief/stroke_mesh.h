// StrokeMesh: one inflated volumetric stroke in relief space — x right, y up, canvas width = 1, z up.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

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
};

}  // namespace relievo
