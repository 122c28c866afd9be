#include "penink/stretching.h"

#include <cmath>

namespace relievo {

std::vector<FaceFrame> face_frames(const Mesh& mesh, const SurfaceDomain& domain) {
  std::vector<FaceFrame> frames(mesh.triangles.size());
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    const glm::uvec3 t = mesh.triangles[f];
    const glm::vec3 e1 = mesh.positions[t.y] - mesh.positions[t.x];
    const glm::vec3 e2 = mesh.positions[t.z] - mesh.positions[t.x];
    const glm::vec2 w1 = domain.corner_uv[f][1] - domain.corner_uv[f][0];
    const glm::vec2 w2 = domain.corner_uv[f][2] - domain.corner_uv[f][0];
    const float det = w1.x * w2.y - w2.x * w1.y;
    if (!(std::abs(det) > 1e-20f)) continue;
    // [e1 e2] = [dp_du dp_dv] [w1 w2], so [dp_du dp_dv] = [e1 e2] [w1 w2]⁻¹.
    const float inv = 1.0f / det;
    frames[f].dp_du = (e1 * w2.y - e2 * w1.y) * inv;
    frames[f].dp_dv = (e2 * w1.x - e1 * w2.x) * inv;
  }
  return frames;
}

PixelProjection::PixelProjection(const Camera& camera)
    : view_projection(camera.view_projection()), width(float(camera.width)), height(float(camera.height)) {}

glm::vec2 PixelProjection::pixel(glm::vec3 p) const {
  const glm::vec4 c = view_projection * glm::vec4(p, 1.0f);
  return {(c.x / c.w * 0.5f + 0.5f) * width, (0.5f - c.y / c.w * 0.5f) * height};
}

glm::mat3x2 PixelProjection::derivative(glm::vec3 p) const {
  const glm::vec4 c = view_projection * glm::vec4(p, 1.0f);
  glm::mat3x2 d;
  for (int k = 0; k < 3; ++k) {
    // Column k of the 4×4 matrix's upper rows is ∂c/∂p_k.
    const glm::vec4 dc(view_projection[k][0], view_projection[k][1], view_projection[k][2],
                       view_projection[k][3]);
    const float inv_w2 = 1.0f / (c.w * c.w);
    const float dx = (dc.x * c.w - c.x * dc.w) * inv_w2, dy = (dc.y * c.w - c.y * dc.w) * inv_w2;
    d[k] = glm::vec2(0.5f * width * dx, -0.5f * height * dy);
  }
  return d;
}

glm::mat2 image_jacobian(const PixelProjection& projection, glm::vec3 p, const FaceFrame& frame) {
  const glm::mat3x2 d = projection.derivative(p);
  return glm::mat2(d * frame.dp_du, d * frame.dp_dv);
}

float stretching_factor(const glm::mat2& j, glm::vec2 n) {
  // glm is column-major: j[0] = (X_u, Y_u), j[1] = (X_v, Y_v).
  const float xu = j[0][0], yu = j[0][1], xv = j[1][0], yv = j[1][1];
  const float det = xu * yv - xv * yu;
  const float a = n.x, b = n.y;
  const float p = a * yv - b * yu, q = b * xu - a * xv;
  const float denominator = p * p + q * q;
  if (!(denominator > 0.0f)) return 0.0f;
  const float rho = std::sqrt(det * det * (a * a + b * b) / denominator);
  return std::isfinite(rho) ? rho : 0.0f;
}

}  // namespace relievo
