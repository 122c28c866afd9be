// The stretching factor of Winkenbach & Salesin 1996 (equation (1), Appendix A): how far apart in the
// image two parallel parameter-domain lines a·u + b·v + c = 0 and a·u + b·v + c + ε = 0 land, per unit
// of their parameter-domain distance, under M = V ∘ σ (surface, then perspective view). On a triangle
// mesh σ is affine per face, so its uv derivatives are constant per face and the Jacobian of M at a point
// is the projection's derivative there times them.
#pragma once

#include <glm/glm.hpp>

#include <vector>

#include "canvas/camera.h"
#include "mesh/mesh.h"
#include "penink/domain.h"

namespace relievo {

/// ∂σ/∂u and ∂σ/∂v of one face (model units per uv unit); zero for a face with a degenerate uv triangle.
struct FaceFrame {
  glm::vec3 dp_du{0.0f};
  glm::vec3 dp_dv{0.0f};
};

/// The frame of every face of `mesh` under `domain` (#F).
std::vector<FaceFrame> face_frames(const Mesh& mesh, const SurfaceDomain& domain);

/// The projection of a camera as pixel coordinates of model points, with its derivative.
struct PixelProjection {
  glm::mat4 view_projection{1.0f};
  float width = 0.0f, height = 0.0f;  ///< canvas size, pixels

  explicit PixelProjection(const Camera& camera);
  /// Pixel position (x right, y down) of a model point in front of the camera.
  glm::vec2 pixel(glm::vec3 p) const;
  /// d pixel / d p at model point p (2 × 3, as columns of glm::mat3x2).
  glm::mat3x2 derivative(glm::vec3 p) const;
};

/// J = [X_u X_v; Y_u Y_v] of M at model point p on a face with `frame` (columns: ∂/∂u, ∂/∂v; pixels per
/// uv unit).
glm::mat2 image_jacobian(const PixelProjection& projection, glm::vec3 p, const FaceFrame& frame);

/// ρ of equation (1) for lines with implicit coefficients (a, b) = line_normal:
/// ρ = sqrt((X_u Y_v − X_v Y_u)² (a² + b²) / ((a Y_v − b Y_u)² + (b X_u − a X_v)²)).
/// 0 where J is singular (the lines collapse onto one another) or line_normal is zero.
float stretching_factor(const glm::mat2& jacobian, glm::vec2 line_normal);

}  // namespace relievo
