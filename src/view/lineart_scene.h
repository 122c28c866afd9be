// The line-art mode's data (mode 5): the drawing, its LIC image, the editable segmentation and the
// settings that made them, from a `relievo lineart` output folder (load_lineart_folder) or from a run of
// the line-art family on the model in memory (regenerate_lineart, on the regenerate worker), which is
// the command's own code path: canvas → render_lineart, with edited segments as `--segments` reads them.
#pragma once

#include <filesystem>
#include <glm/glm.hpp>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/image.h"
#include "lineart/lineart.h"
#include "lineart/segmentation.h"
#include "mesh/mesh.h"
#include "pipeline/pipeline_params.h"

namespace relievo::view {

class JobProgress;

/// What a line-art run needs besides the model: the canvas (size, camera, light) and the family's
/// parameters, with the seed of the silhouettes and the LIC noise.
struct LineartSettings {
  PipelineParams pipeline;
  LineartParams params;
};

struct LineartScene {
  Image<float> drawing;       ///< grey in [0, 1] (0 = ink), as lineart.png
  Image<float> lic;           ///< the LIC image, grey; empty when unknown (a folder without lic.png)
  Segmentation segmentation;  ///< regions and their labels (polygon_labels over object_id)
  Image<int32_t> object_id;   ///< the canvas's coverage (kBackground off the model; all 0 when unknown)
  std::vector<std::vector<glm::vec2>> backbones;  ///< the fishbones' backbones, pixels (a run's only)
  LineartSettings settings;                       ///< what made the drawing
  LineartCounts counts;                           ///< regions and strokes of a run (a folder's report's)
  std::filesystem::path folder;                   ///< the output folder it came from; empty for a run

  bool ready() const { return !drawing.empty(); }
  glm::ivec2 size() const { return {drawing.width, drawing.height}; }
};

/// The interactive default: the family's defaults on a 512-pixel canvas.
LineartSettings interactive_lineart_settings();

/// The settings of a `relievo lineart` report's "parameters" (size, yaw_degrees, pitch_degrees, light,
/// directional_light, seed and the family's parameters; missing ones keep their defaults).
/// @throws InputError naming `source` for a wrong type or a value out of range.
LineartSettings lineart_settings_json(const nlohmann::json& parameters, const std::string& source);

/// A report.json of `relievo lineart`: its parameters hold the family's spacing and c_min.
bool is_lineart_report(const nlohmann::json& report);

/// Reads a lineart output folder: lineart.png, lic.png (when present), segments.json and report.json's
/// parameters. With the model (the one the report names, when it still exists) the canvas is rendered
/// for its coverage, so the regions' labels are exactly those `--segments` will read.
/// @throws InputError naming the file for a missing or unreadable product or sizes that disagree.
LineartScene load_lineart_folder(const std::filesystem::path& folder, const nlohmann::json& report,
                                 const Mesh* model);

/// The line-art family on `model`: the canvas, then render_lineart with `segments` (an edited partition;
/// none = the automatic one), reporting each stage to `progress`. Deterministic.
/// @throws InputError from the stages (e.g. segments that do not fit the canvas).
LineartScene regenerate_lineart(const Mesh& model, const LineartSettings& settings,
                                const std::optional<SegmentsFile>& segments, JobProgress& progress);

/// The canvas of `a` and `b` is the same (size and camera), so segments drawn on one fit the other.
bool same_canvas(const LineartSettings& a, const LineartSettings& b);

/// The panel widgets of the line-art parameters (lineart_panel.cpp), in the current Gui frame.
void draw_lineart_controls(LineartSettings& settings);

}  // namespace relievo::view
