// VertexPainter: the model-mode brush: picks the point under the cursor (CPU ray cast) and applies a dab
// (vertex_brush.h) there. Holds the neighbour lists of the mesh it paints, for the smooth brush.
#pragma once

#include <optional>

#include "mesh/mesh.h"
#include "view/mesh_pick.h"
#include "view/orbit_camera.h"
#include "view/vertex_brush.h"

namespace relievo::view {

class VertexPainter {
 public:
  /// Prepares for painting `mesh` (neighbours, bounding radius). Call again when the mesh changes.
  void set_mesh(const Mesh& mesh);
  /// Paints one dab where `ray` hits the mesh. @return whether any colour changed.
  bool dab(Mesh* mesh, const Ray& ray, const BrushSettings& brush);
  /// Where the ray would paint (for the brush cursor), or nothing.
  std::optional<MeshHit> hover(const Mesh& mesh, const Ray& ray) const { return pick_mesh(mesh, ray); }
  float model_radius() const { return radius_; }

 private:
  VertexNeighbours neighbours_;
  float radius_ = 1.0f;
};

}  // namespace relievo::view
