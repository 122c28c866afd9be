// raise_spine_dips: the jag fix of volumetric-strokes.txt §2.3.3 (Figs. 9–10) — a spine vertex lower than
// all of its spine neighbours takes their interpolated height, so the crest has no notches.
#pragma once

#include <cstddef>
#include <glm/glm.hpp>
#include <span>
#include <vector>

namespace relievo {

/// For every vertex with two or more spine neighbours whose height is below all of theirs: height ←
/// the neighbours' heights interpolated by distance (for two neighbours a, b: linear along a–v–b; for
/// more, inverse-distance weights), for up to four sweeps in vertex order; a final pass raises any dip left
/// to its lowest neighbour's height, so afterwards no vertex is lower than all its spine neighbours.
/// Vertices with one neighbour (branch ends) are left alone: their lower height rounds the stroke's tip.
/// @param spine_edges  the spine graph over vertex indices
/// @param xy           vertex positions in the plane (indexed like height)
/// @param height       heights, changed in place
/// @return the number of changes
size_t raise_spine_dips(std::span<const glm::uvec2> spine_edges, std::span<const glm::vec2> xy,
                        std::span<float> height);

/// Counts the vertices with two or more spine neighbours that are lower than all of them by more than
/// `tolerance` (0 after raise_spine_dips).
size_t count_spine_dips(std::span<const glm::uvec2> spine_edges, std::span<const float> height,
                        float tolerance = 0.0f);

}  // namespace relievo
