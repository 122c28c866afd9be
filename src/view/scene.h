// Scene: everything the viewer shows, as plain data. It comes from the input (a model file or a `relievo
// generate` output folder, see load_scene) and from each regenerate run (see pipeline.h); the main thread
// uploads it to the renderers.
#pragma once

#include <filesystem>
#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <vector>

#include "compose/bake.h"
#include "core/png.h"
#include "export/generate_params.h"
#include "mesh/mesh.h"
#include "relief/stroke_mesh.h"
#include "strokes/stroke.h"
#include "view/lineart_scene.h"
#include "view/relief_renderer.h"

namespace relievo::view {

struct Scene {
  Mesh model;                        ///< the painted model (model mode, painting, regenerate); empty = none
  std::filesystem::path model_path;  ///< where it came from (empty when unknown)
  ReliefImages relief;               ///< relief maps (relief mode); empty height = none
  std::vector<StrokeMesh> stroke_meshes;        ///< placed volumetric strokes, relief space (mesh mode)
  std::vector<Stroke> strokes;                  ///< planar strokes, canvas pixels (strokes mode)
  glm::ivec2 canvas_size{0};                    ///< pixels of the canvas the strokes were painted on
  glm::vec3 canvas_color{0.86f, 0.83f, 0.76f};  ///< linear RGB of unpainted canvas
  std::optional<glm::vec3> light;               ///< relief-space point light of the preview, when known
  std::string style;                            ///< "oil", "clay", "bronze", "stone", or empty
  GenerateParams parameters;                    ///< the generate run's parameters (report.json), when known
  bool has_parameters = false;
  std::optional<LineartScene> lineart;  ///< the line drawing and its segments (line-art mode)

  bool has_model() const { return !model.positions.empty(); }
  bool has_relief() const { return !relief.height.empty(); }

  /// Relief-space canvas size (1, H / W), from the maps or the canvas; (1, 1) when neither exists.
  glm::vec2 extent() const;
};

/// Reads INPUT: a generate output folder (height.png, normal.png, albedo.png and report.json, whose
/// maps.height_scale decodes the 16-bit heights; its "parameters", "style" and "preview.light_position"
/// set the pipeline, material and light), a lineart output folder (recognised by its report.json, see
/// load_lineart_folder), or a model file (load_mesh). A folder's report's "model" is loaded too when it
/// still exists (a relative path: to the folder, then to the working directory).
/// @throws InputError naming the file and the reason (missing, unreadable, inconsistent sizes).
Scene load_scene(const std::filesystem::path& input);

/// Decodes baked maps: heights 16-bit × height_scale / 65535; normals and albedo keep their 8-bit
/// encodings (see ReliefImages). @throws InputError when sizes differ.
ReliefImages decode_relief_maps(const Image<uint16_t>& height, float height_scale, const Image<Rgba8>& normal,
                                const Image<Rgba8>& albedo);
/// The same for maps baked in memory.
ReliefImages relief_images(const ReliefMaps& maps);

}  // namespace relievo::view
