// sample_surface_seeds: stroke seeds that live on the model's surface, so an animation's strokes move with
// it. Area-weighted variable-radius Poisson disk sampling on the triangles (dart throwing over a dense,
// area-weighted candidate set), the radius following the interpolated red channel as the canvas sampler's
// does on screen, and a fixed priority order: seeds accepted at a coarse spacing come first, then those
// filling in at finer spacings (a hierarchy of Poisson sets, as a bit-reversal order is for hatches): the
// seeds of the levels down to any one are a Poisson set at that level's spacing, so a frame shows a seed
// when its level's spacing, seen on screen, is at least the screen sampler's radius (frame_seeds.h).
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <glm/glm.hpp>
#include <vector>

#include "mesh/mesh.h"

namespace relievo {

/// A seed on the surface. Its index in SurfaceSeeds::seeds is its id and its priority (0 = first).
struct SurfaceSeed {
  glm::vec3 position{0.0f};  ///< model space
  glm::vec3 normal{0.0f};    ///< unit face normal, model space (faces counter-clockwise from outside)
  float detail = 0.0f;       ///< interpolated red channel, [0, 1] (0.5 without colours)
  float radius = 0.0f;       ///< model units: its disk radius at the finest level
  float spacing = 0.0f;      ///< model units: radius × the scale of the level it was accepted at
  uint32_t face = 0;         ///< triangle it lies on
  uint32_t object = 0;       ///< the face's object (Mesh::object_of)
};

struct SurfaceSeedParams {
  /// Model units: the finest disk radius where detail = 1 and where detail = 0; 0 < radius_min <=
  /// radius_max <= 64 radius_min. Set from the screen sampler radii by seed_radii_for_camera.
  float radius_min = 0.01f;
  float radius_max = 0.04f;
  /// Levels of the priority hierarchy, in [1, 16]: level l accepts seeds at level_ratio^(levels-1-l) times
  /// the finest radius, so level 0 is the sparsest and the last level the finest.
  int levels = 8;
  float level_ratio = 1.189207f;  ///< spacing ratio of consecutive levels (2^(1/4)), in (1, 2]
  /// Candidates thrown per disk area of the finest radius, in [1, 100] (more = closer to a maximal set).
  float candidates_per_disk = 4.0f;
};

struct SurfaceSeedReport {
  size_t candidates = 0;
  size_t seeds = 0;
  std::vector<size_t> per_level;  ///< seeds accepted at each level
  double ms = 0.0;
};

struct SurfaceSeeds {
  std::vector<SurfaceSeed> seeds;  ///< in priority order
  SurfaceSeedReport report;
};

/// Samples the surface. Guarantees: radius = lerp(radius_max, radius_min, detail); every seed q before a
/// seed p (in the order) lies at least p.spacing / p.radius × min(p.radius, q.radius) from it (Euclidean,
/// model space), so the seeds of levels 0..l are a variable-radius Poisson set at that level's spacing;
/// the level scale spacing / radius does not grow along the order. Same mesh, params and seed → same seeds in
/// the same order.
/// @throws InputError for a mesh without triangles, out-of-range indices or params.
SurfaceSeeds sample_surface_seeds(const Mesh& mesh, const SurfaceSeedParams& params = {}, uint64_t seed = 1);

/// The model-space radii that give, at view depth `nearest_depth` (the closest the surface comes to any
/// camera of the animation), screen spacings of `fraction` × the screen sampler radii r_min_px / r_max_px
/// for a focal length of `focal_px` pixels; farther or tilted surface gets denser on screen, and the
/// frame's selection thins it to the sampler radius.
SurfaceSeedParams seed_radii_for_camera(float r_min_px, float r_max_px, float nearest_depth, float focal_px,
                                        float fraction = 0.6f);

/// Writes the seeds as JSON {"version": 1, "seeds": [[x, y, z, nx, ny, nz, detail, radius, spacing, face,
/// object],
/// ...]} (floats with round-trip precision). @throws IoError when the file cannot be written.
void write_surface_seeds(const std::filesystem::path& path, const SurfaceSeeds& seeds);

/// Reads a file written by write_surface_seeds. @throws IoError / InputError for a missing or malformed file.
SurfaceSeeds read_surface_seeds(const std::filesystem::path& path);

}  // namespace relievo
