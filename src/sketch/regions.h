// Sketch regions: parts of the picture drawn with their own pencil and stroke parameters (the paper's
// §4: a portrait's face, hair, eyes, ... each with its own settings). A region is a simple polygon in
// image pixels; where regions overlap, the one listed last wins; pixels outside every region belong to
// the default region (the command's own settings). Read from a JSON file (read_regions) or placed by the
// face template of a portrait (portrait.h).
#pragma once

#include <cstdint>
#include <filesystem>
#include <glm/glm.hpp>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/image.h"

namespace relievo {

/// One region's polygon and drawing parameters.
struct SketchRegion {
  std::string name;                ///< for reports ("hair", "left-eye", ...); unique within a set
  std::vector<glm::vec2> polygon;  ///< image pixels, x right, y down; >= 3 points, implicitly closed
  std::string pencil = "HB";       ///< hardness 9H … H, F, HB, B … 8B
  float cell_size = 24.0f;         ///< bottom grid cell, pixels, in [15, 36]
  float density = 1.0f;            ///< multiplier of the strokes per cell, in [0, 10]
  float k1 = 1.0f;                 ///< weight of the cell's mean intensity in its stroke count, in [0, 100]
  float k2 = 1.0f;  ///< weight of the cell's histogram entropy in its stroke count, in [0, 100]
};

/// The ranges read_regions checks (closed intervals).
inline constexpr float kCellSizeMin = 15.0f, kCellSizeMax = 36.0f;  // the paper's §3.3.1: 15–36 px
inline constexpr float kDensityMax = 10.0f;
inline constexpr float kWeightMax = 100.0f;  // k1 and k2

/// A pencil's place on the hardness scale: 0 for 9H (hardest) … 8 for H, 9 for F, 10 for HB, 11 for B …
/// 18 for 8B (softest); nullopt for any other name (names are case-sensitive: "2B", not "2b").
std::optional<int> pencil_grade(const std::string& pencil);

/// Reads a regions file: {"regions": [{"name", "polygon": [[x, y], ...], "pencil", "cell_size",
/// "density", "k1", "k2"}, ...]} (every field but polygon optional, defaults as above).
/// @throws InputError (one line naming the file and the fault) for a missing or malformed file, a
///         polygon with fewer than 3 points or non-finite coordinates, a polygon entirely outside the
///         width × height image (no pixel centre inside it), an unknown pencil, a value out of its range,
///         a field of the wrong type, or two regions of the same name. Regions without a name are
///         called "region-N" (N their index), which must not clash either.
std::vector<SketchRegion> read_regions(const std::filesystem::path& path, int width, int height);

/// The regions of a parsed regions document, checked as read_regions does; messages start with
/// "<source>: ".
/// @throws InputError for any fault of the document.
std::vector<SketchRegion> parse_regions(const nlohmann::json& doc, const std::string& source, int width,
                                        int height);

/// The region of every pixel (index into `regions`, the last containing polygon by the even-odd rule at
/// the pixel centre), -1 where none contains it.
Image<int32_t> region_labels(const std::vector<SketchRegion>& regions, int width, int height);

}  // namespace relievo
