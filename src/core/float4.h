// Float4: four floats in one SIMD register (SSE on x86-64, NEON on ARM) for inner loops of the mesh and
// relief code, through std::experimental::simd (libstdc++). Lane arithmetic is IEEE single precision like
// scalar code, so kernels written with it can give bit for bit the results of their scalar form.
#pragma once

#include <experimental/simd>
#include <glm/glm.hpp>

namespace relievo {

using Float4 = std::experimental::simd<float, std::experimental::simd_abi::deduce_t<float, 4>>;

/// The four components of p in one register (one load).
inline Float4 load4(const glm::vec4& p) {
  return Float4(&p.x, std::experimental::element_aligned);
}

}  // namespace relievo
