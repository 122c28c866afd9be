// Small reliefs and models built in code, exported by the round-trip tests and by the validator samples.
#pragma once

#include <cmath>

#include "compose/bake.h"
#include "compose/compose.h"
#include "compose/stroke_domes.h"
#include "helpers.h"
#include "mesh/mesh.h"

namespace relievo::test {

inline Relief sample_relief() {
  return compose(make_random_domes(25, 17, 0.75f), {160, 120});
}

/// A smooth round form base (height 0.1 at the top, cos² profile, 0 outside an ellipse) under
/// sample_relief's strokes.
inline Relief sample_relief_on_base() {
  Image<float> base(160, 120, 0.0f);
  for (int j = 0; j < base.height; ++j)
    for (int i = 0; i < base.width; ++i) {
      const float u = (float(i) + 0.5f) / 80.0f - 1.0f, v = (float(j) + 0.5f) / 60.0f - 1.0f;
      const float r2 = (u * u + v * v) / 0.6f;
      if (r2 < 1.0f) base(i, j) = 0.1f * std::pow(std::cos(1.5707964f * std::sqrt(r2)), 2.0f);
    }
  return compose(make_random_domes(25, 17, 0.75f), {160, 120}, {}, &base);
}

/// A sphere painted red on one half, with a split-normal cube beside it (hard edges for the hull).
inline Mesh sample_model() {
  Mesh m = make_sphere(1.0f, 16, 32, true);
  const Mesh cube = make_cube(0.4f);
  const unsigned base = unsigned(m.positions.size());
  for (size_t i = 0; i < cube.positions.size(); ++i) {
    m.positions.push_back(cube.positions[i] + glm::vec3(1.8f, 0.0f, 0.0f));
    m.normals.push_back(cube.normals[i]);
    m.colors.push_back(glm::vec4(0.3f, 0.2f, 0.9f, 1.0f));
  }
  for (const glm::uvec3& t : cube.triangles) m.triangles.push_back(t + base);
  return m;
}

}  // namespace relievo::test
