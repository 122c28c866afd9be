// Fishbones (§6): per region a backbone traced along the minimum curvature direction from a seed
// (forward Euler), samples on it at constant arc length, key-ribs traced along the maximum curvature
// from chosen samples, and blended ribs in between, built from the key-ribs' edge/angle representation
// [E0, {αi}] as [G0, {(1 − t)αi + tβi}]. Every rib is a polygon of constant edge length h on both sides
// of its backbone sample, so the ribs form a matrix (row = rib, column = vertex index k).
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "core/image.h"

namespace relievo {

/// A rib in the edge/angle representation: the first edge E0 (length h, pointing to the positive side)
/// and the turning angles between successive edges on each side. The negative side starts with −E0.
struct RibShape {
  glm::vec2 first_edge{0.0f};   ///< E0
  std::vector<float> forward;   ///< α1, α2, … (radians, counter-clockwise in pixel space) on the + side
  std::vector<float> backward;  ///< α−1, α−2, … on the − side
};

/// A rib's vertices p_k: origin p0 (on the backbone), then k = 1, 2, … and k = −1, −2, ….
struct Rib {
  glm::vec2 origin{0.0f};
  std::vector<glm::vec2> forward;   ///< p1, p2, …
  std::vector<glm::vec2> backward;  ///< p−1, p−2, …
  bool key = false;                 ///< traced (a key-rib) rather than blended

  /// Vertex k (k may be negative); null when the rib has none there.
  const glm::vec2* vertex(int k) const;
  /// All vertices in order p−n … p0 … pm.
  std::vector<glm::vec2> polyline() const;
};

/// Where a streamline may go: pixels whose label equals `label` (and, with a coherence image, whose
/// direction coherence is at least min_coherence: streamlines stay out of the field's singularities).
struct TraceDomain {
  const Image<int32_t>* labels = nullptr;
  int32_t label = 0;
  const Image<float>* coherence = nullptr;
  float min_coherence = 0.0f;
  bool inside(glm::vec2 p) const;
};

/// Forward Euler along a sign-free field from `start`, in both directions, with `step` pixels per step,
/// until the domain ends, the field vanishes, the line turns more than 60° in one step or returns to
/// within a step of its start, or `max_steps` are made on a side, or the line has turned more than
/// `max_turn_degrees` away from its first direction (180 or more: no limit). The result runs from one
/// end to the other.
std::vector<glm::vec2> trace_streamline(const Image<glm::vec2>& field, const TraceDomain& domain,
                                        glm::vec2 start, float step, int max_steps,
                                        float max_turn_degrees = 180.0f);

/// The polyline resampled at constant arc length `spacing`, from its first point.
std::vector<glm::vec2> resample_polyline(const std::vector<glm::vec2>& line, float spacing);

/// Traces a key-rib from p0 along `field` (maximum curvature) with edge length h on both sides, the
/// positive side leaving along `positive` (its sign only matters).
Rib trace_rib(const Image<glm::vec2>& field, const TraceDomain& domain, glm::vec2 p0, glm::vec2 positive,
              float h, int max_steps, float max_turn_degrees = 180.0f);

/// The edge/angle representation of a rib (edge length h).
RibShape rib_shape(const Rib& rib);

/// The paper's blend of two key-rib shapes: G0 at the angle (1 − t)·angle(E0) + t·angle(F0) (the shorter
/// way round), γi = (1 − t)αi + tβi; where one shape is shorter its missing angles count as 0 and the
/// side gets (1 − t)·n_a + t·n_b edges, rounded. t = 0 gives `a`, t = 1 gives `b`.
RibShape blend_ribs(const RibShape& a, const RibShape& b, float t);

/// The vertices of a shape from p0 (the paper's vertex formula): p_k = p0 + G0 + h Σ_{i<k} (cos θi,
/// sin θi) with θi = angle(G0) + Σ_{j≤i} γj, and the same with −G0 and γ−j for negative k; each side is
/// cut before its first vertex outside the domain (with `extend` extra straight edges allowed past the
/// shape's own length while the domain lasts).
Rib build_rib(const RibShape& shape, glm::vec2 p0, float h, const TraceDomain& domain, int extend);

struct FishboneParams {
  float spacing = 5.0f;        ///< backbone sample distance = rib distance, pixels
  float edge_length = 2.5f;    ///< rib edge length h, pixels
  float backbone_step = 1.0f;  ///< Euler step along the backbone, pixels
  int key_rib_every = 8;       ///< automatic key-ribs: every this many backbone samples (and at both ends)
  int max_steps = 4096;
  float backbone_turn_degrees = 75.0f;  ///< a backbone ends where it has turned this far from its seed's
                                        ///< direction (a spiralling backbone fans its ribs out)
  int min_backbone_samples = 5;         ///< shorter backbones give no fishbone
  float rib_turn_degrees = 110.0f;  ///< the same for key-ribs, from their first edge
  int filler_depth = 3;             ///< levels of filler ribs where neighbouring ribs diverge (0: none)
};

struct Fishbone {
  std::vector<glm::vec2> backbone;  ///< samples at constant arc length (spacing)
  std::vector<int> key_samples;     ///< indices into backbone of the key-ribs, increasing
  std::vector<Rib> ribs;            ///< one per backbone sample, in backbone order
  std::vector<Rib> fillers;         ///< filler ribs in the gaps where ribs diverge (filler_ribs.h)
};

/// The backbone samples from a seed (traced along `min_field`).
std::vector<glm::vec2> trace_backbone(const Image<glm::vec2>& min_field, const TraceDomain& domain,
                                      glm::vec2 seed, const FishboneParams& params);

/// The fishbone of one region: backbone from `seed`, key-ribs at the backbone samples nearest to
/// `key_seeds` (automatic ones every key_rib_every samples when empty; both ends always), blended ribs
/// in between, and filler ribs where neighbouring ribs diverge. Empty when the backbone has fewer than
/// min_backbone_samples samples.
Fishbone build_fishbone(const Image<glm::vec2>& max_field, const Image<glm::vec2>& min_field,
                        const TraceDomain& domain, glm::vec2 seed, const std::vector<glm::vec2>& key_seeds,
                        const FishboneParams& params);

}  // namespace relievo
