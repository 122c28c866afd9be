// read_regions and region_labels (regions.h).
#include "sketch/regions.h"

#include <array>
#include <cmath>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "core/error.h"
#include "core/report.h"
#include "vector/polygon_raster.h"

namespace relievo {

namespace {

constexpr std::array<const char*, 19> kPencils = {"9H", "8H", "7H", "6H", "5H", "4H", "3H", "2H", "H", "F",
                                                  "HB", "B",  "2B", "3B", "4B", "5B", "6B", "7B", "8B"};

float read_number(const nlohmann::json& region, const char* key, float fallback, float lo, float hi,
                  const std::string& what) {
  if (!region.contains(key)) return fallback;
  const nlohmann::json& value = region[key];
  if (!value.is_number()) throw InputError(what + "'s " + key + " is not a number");
  const double v = value.get<double>();
  if (!(v >= lo && v <= hi)) {
    std::ostringstream message;
    message << what << "'s " << key << " " << v << " is outside [" << lo << ", " << hi << "]";
    throw InputError(message.str());
  }
  return float(v);
}

std::vector<glm::vec2> read_polygon(const nlohmann::json& region, const std::string& what) {
  if (!region.contains("polygon")) throw InputError(what + " has no polygon");
  const nlohmann::json& points = region["polygon"];
  if (!points.is_array()) throw InputError(what + "'s polygon is not a list of [x, y] points");
  if (points.size() < 3)
    throw InputError(what + "'s polygon has " + std::to_string(points.size()) + " points, needs at least 3");
  std::vector<glm::vec2> polygon;
  for (size_t i = 0; i < points.size(); ++i) {
    const nlohmann::json& p = points[i];
    const std::string point = what + "'s polygon point " + std::to_string(i);
    if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number())
      throw InputError(point + " is not [x, y]");
    const double x = p[0].get<double>(), y = p[1].get<double>();
    // Finite in double may still overflow float: both count as non-finite.
    if (!std::isfinite(float(x)) || !std::isfinite(float(y))) throw InputError(point + " is not finite");
    polygon.emplace_back(float(x), float(y));
  }
  return polygon;
}

SketchRegion read_region(const nlohmann::json& value, size_t index, int width, int height) {
  std::string what = "region " + std::to_string(index);
  if (!value.is_object()) throw InputError(what + " is not an object");
  SketchRegion region;
  region.name = "region-" + std::to_string(index);
  if (value.contains("name")) {
    if (!value["name"].is_string() || value["name"].get<std::string>().empty())
      throw InputError(what + "'s name is not a non-empty string");
    region.name = value["name"].get<std::string>();
    what += " (\"" + region.name + "\")";
  }
  region.polygon = read_polygon(value, what);
  if (even_odd_spans(region.polygon, width, height).empty())
    throw InputError(what + "'s polygon covers no pixel of the " + std::to_string(width) + "x" +
                     std::to_string(height) + " image");
  if (value.contains("pencil")) {
    if (!value["pencil"].is_string()) throw InputError(what + "'s pencil is not a string");
    region.pencil = value["pencil"].get<std::string>();
    if (!pencil_grade(region.pencil))
      throw InputError(what + "'s pencil \"" + region.pencil + "\" is none of 9H…H, F, HB, B…8B");
  }
  region.cell_size = read_number(value, "cell_size", region.cell_size, kCellSizeMin, kCellSizeMax, what);
  region.density = read_number(value, "density", region.density, 0.0f, kDensityMax, what);
  region.k1 = read_number(value, "k1", region.k1, 0.0f, kWeightMax, what);
  region.k2 = read_number(value, "k2", region.k2, 0.0f, kWeightMax, what);
  return region;
}

}  // namespace

std::optional<int> pencil_grade(const std::string& pencil) {
  for (size_t i = 0; i < kPencils.size(); ++i)
    if (pencil == kPencils[i]) return int(i);
  return std::nullopt;
}

std::vector<SketchRegion> parse_regions(const nlohmann::json& doc, const std::string& source, int width,
                                        int height) {
  std::vector<SketchRegion> regions;
  try {
    if (!doc.is_object() || !doc.contains("regions") || !doc["regions"].is_array())
      throw InputError("expected an object with a \"regions\" list");
    std::set<std::string> names;
    for (size_t i = 0; i < doc["regions"].size(); ++i) {
      regions.push_back(read_region(doc["regions"][i], i, width, height));
      if (!names.insert(regions.back().name).second)
        throw InputError("region " + std::to_string(i) + " repeats the name \"" + regions.back().name + "\"");
    }
  } catch (const InputError& e) {
    throw InputError(source, e.what());
  }
  return regions;
}

std::vector<SketchRegion> read_regions(const std::filesystem::path& path, int width, int height) {
  // read_json: InputError naming the file when it is missing, unreadable or not JSON.
  return parse_regions(read_json(path), path.string(), width, height);
}

Image<int32_t> region_labels(const std::vector<SketchRegion>& regions, int width, int height) {
  Image<int32_t> labels(std::max(width, 0), std::max(height, 0), -1);
  for (size_t i = 0; i < regions.size(); ++i)
    for (const PixelSpan& span : even_odd_spans(regions[i].polygon, labels.width, labels.height))
      std::fill(&labels(span.x_begin, span.y), &labels(span.x_begin, span.y) + (span.x_end - span.x_begin),
                int32_t(i));
  return labels;
}

}  // namespace relievo
