// Vertex painting of the red channel (the detail / outline weight): one brush dab at a point on the mesh.
// Beyond the papers: the adaptive-stylization dissertation's future work asks for an interactive paint tool.
#pragma once

#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "mesh/mesh.h"

namespace relievo::view {

enum class BrushMode { add, erase, smooth };

struct BrushSettings {
  float radius = 0.15f;   ///< fraction of the model's bounding radius
  float strength = 0.5f;  ///< per dab at the brush centre, in [0, 1]
  BrushMode mode = BrushMode::add;
};

/// Vertex neighbours (CSR): the vertices sharing an edge with vertex v are
/// neighbours[offsets[v] .. offsets[v + 1]).
struct VertexNeighbours {
  std::vector<uint32_t> offsets;  ///< #V + 1
  std::vector<uint32_t> neighbours;
};
VertexNeighbours vertex_neighbours(const Mesh& mesh);

/// Applies one dab centred at `center` (model space). Each vertex within radius gets weight
/// w = strength · (1 − (d / radius)²)²; add: r ← r + w (1 − r); erase: r ← r − w r;
/// smooth: r ← r + w (mean of the neighbours' r − r). Vertices whose normal faces away from `view_direction`
/// (unit, from the eye toward the model; zero = no test) are left alone so paint does not bleed through.
/// @param model_radius  the bounding radius the brush radius is a fraction of
/// @return the number of vertices whose red channel changed
size_t paint_dab(Mesh* mesh, glm::vec3 center, glm::vec3 view_direction, const BrushSettings& brush,
                 float model_radius, const VertexNeighbours& neighbours);

}  // namespace relievo::view
