#include "view/vertex_painter.h"

namespace relievo::view {

void VertexPainter::set_mesh(const Mesh& mesh) {
  neighbours_ = vertex_neighbours(mesh);
  radius_ = bounding_sphere(mesh).radius;
}

bool VertexPainter::dab(Mesh* mesh, const Ray& ray, const BrushSettings& brush) {
  const std::optional<MeshHit> hit = pick_mesh(*mesh, ray);
  if (!hit) return false;
  return paint_dab(mesh, hit->position, ray.direction, brush, radius_, neighbours_) > 0;
}

}  // namespace relievo::view
