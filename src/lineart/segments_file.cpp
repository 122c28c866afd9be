// Reading segments.json back (parse_segments, edited_segmentation, polygon_labels) and segments_image
// (segmentation.h).
#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"
#include "core/file_io.h"
#include "lineart/segmentation.h"
#include "vector/polygon_raster.h"

namespace relievo {

namespace {

glm::vec2 read_point(const nlohmann::json& value, const std::string& what) {
  if (!value.is_array() || value.size() != 2 || !value[0].is_number() || !value[1].is_number())
    throw InputError(what + " is not a point [x, y]");
  const glm::vec2 p(value[0].get<float>(), value[1].get<float>());
  if (!std::isfinite(p.x) || !std::isfinite(p.y)) throw InputError(what + " is not finite");
  return p;
}

Region read_region(const nlohmann::json& value, size_t index) {
  const std::string name = "region " + std::to_string(index);
  if (!value.is_object()) throw InputError(name + " is not an object");
  Region region;
  const nlohmann::json& boundary = value.contains("boundary") ? value["boundary"] : nlohmann::json();
  if (!boundary.is_array() || boundary.size() < 3)
    throw InputError(name + " needs a boundary of at least 3 points");
  for (size_t i = 0; i < boundary.size(); ++i)
    region.boundary.push_back(read_point(boundary[i], name + " boundary point " + std::to_string(i)));
  if (!value.contains("backbone_seed")) throw InputError(name + " has no backbone_seed");
  region.backbone_seed = read_point(value["backbone_seed"], name + "'s backbone_seed");
  if (value.contains("key_rib_seeds")) {
    const nlohmann::json& keys = value["key_rib_seeds"];
    if (!keys.is_array()) throw InputError(name + "'s key_rib_seeds is not a list");
    for (size_t i = 0; i < keys.size(); ++i)
      region.key_rib_seeds.push_back(read_point(keys[i], name + " key-rib seed " + std::to_string(i)));
  }
  return region;
}

// Even-odd fill of a polygon at pixel centres into labels (covered pixels only).
void fill_region(const std::vector<glm::vec2>& polygon, int32_t id, const Image<int32_t>& object_id,
                 Image<int32_t>* labels) {
  for (const PixelSpan& span : even_odd_spans(polygon, labels->width, labels->height))
    for (int x = span.x_begin; x < span.x_end; ++x)
      if (object_id(x, span.y) != kBackground) (*labels)(x, span.y) = id;
}

bool inside(const Image<int32_t>& labels, glm::vec2 p, int32_t id) {
  const int x = int(std::floor(p.x)), y = int(std::floor(p.y));
  return labels.contains(x, y) && labels(x, y) == id;
}

std::string point_text(glm::vec2 p) {
  return "(" + std::to_string(int(std::lround(p.x))) + ", " + std::to_string(int(std::lround(p.y))) + ")";
}

}  // namespace

Image<int32_t> polygon_labels(const std::vector<Region>& regions, const Image<int32_t>& object_id) {
  Image<int32_t> labels(object_id.width, object_id.height, -1);
  for (size_t i = 0; i < regions.size(); ++i)
    fill_region(regions[i].boundary, int32_t(i), object_id, &labels);
  return labels;
}

void keep_seeds_inside(const EnhancedFrameBuffer& frame, Segmentation* segmentation) {
  const Image<int32_t> labels = polygon_labels(segmentation->regions, frame.object_id);
  for (size_t i = 0; i < segmentation->regions.size(); ++i)
    std::erase_if(segmentation->regions[i].key_rib_seeds,
                  [&](glm::vec2 p) { return !inside(labels, p, int32_t(i)); });
}

SegmentsFile parse_segments(const nlohmann::json& doc, const std::string& source) {
  SegmentsFile file;
  file.source = source;
  try {
    if (!doc.is_object() || !doc.contains("regions") || !doc["regions"].is_array())
      throw InputError("expected an object with a \"regions\" list");
    if (!doc.contains("width") || !doc.contains("height") || !doc["width"].is_number_integer() ||
        !doc["height"].is_number_integer())
      throw InputError("needs the canvas size as integers \"width\" and \"height\"");
    file.width = int(std::clamp<int64_t>(doc["width"].get<int64_t>(), -1, 1 << 20));
    file.height = int(std::clamp<int64_t>(doc["height"].get<int64_t>(), -1, 1 << 20));
    for (size_t i = 0; i < doc["regions"].size(); ++i)
      file.regions.push_back(read_region(doc["regions"][i], i));
  } catch (const InputError& e) {
    throw InputError(source, e.what());
  }
  return file;
}

SegmentsFile read_segments_file(const std::filesystem::path& path) {
  nlohmann::json doc;
  try {
    const std::vector<uint8_t> bytes = read_file(path);
    doc = nlohmann::json::parse(bytes.begin(), bytes.end());
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path.string(), std::string("not valid JSON: ") + e.what());
  }
  return parse_segments(doc, path.string());
}

Segmentation edited_segmentation(const SegmentsFile& file, const EnhancedFrameBuffer& frame) {
  if (file.width != frame.width || file.height != frame.height)
    throw InputError(file.source, "width and height must be the canvas size " + std::to_string(frame.width) +
                                      "x" + std::to_string(frame.height));
  Segmentation result;
  result.regions = file.regions;
  result.labels = polygon_labels(result.regions, frame.object_id);
  for (size_t i = 0; i < result.regions.size(); ++i) {
    Region& region = result.regions[i];
    const std::string name = "region " + std::to_string(i);
    if (!inside(result.labels, region.backbone_seed, int32_t(i)))
      throw InputError(file.source, name + "'s backbone seed " + point_text(region.backbone_seed) +
                                        " lies outside its region");
    for (glm::vec2 p : region.key_rib_seeds)
      if (!inside(result.labels, p, int32_t(i)))
        throw InputError(file.source, name + "'s key-rib seed " + point_text(p) + " lies outside its region");
  }
  count_areas(&result);
  return result;
}

Segmentation read_segments(const std::filesystem::path& path, const EnhancedFrameBuffer& frame) {
  return edited_segmentation(read_segments_file(path), frame);
}

Image<Rgb8> segments_image(const Segmentation& segmentation) {
  const Image<int32_t>& labels = segmentation.labels;
  Image<Rgb8> image(labels.width, labels.height, Rgb8(255));
  for (int y = 0; y < labels.height; ++y)
    for (int x = 0; x < labels.width; ++x) {
      const int32_t l = labels(x, y);
      if (l < 0) continue;
      // Light colours spread round the hue circle by the golden angle.
      const float hue = 6.2831853f * std::fmod(float(l) * 0.618034f, 1.0f);
      const glm::vec3 rgb(0.5f + 0.5f * std::cos(hue), 0.5f + 0.5f * std::cos(hue - 2.0944f),
                          0.5f + 0.5f * std::cos(hue - 4.1888f));
      bool edge = false;
      for (int k = 0; k < 4 && !edge; ++k) {
        const int u = x + (k == 0) - (k == 1), v = y + (k == 2) - (k == 3);
        edge = !labels.contains(u, v) || labels(u, v) != l;
      }
      image(x, y) = edge ? Rgb8(60) : Rgb8(glm::vec3(150.0f) + rgb * 100.0f);
    }
  auto dot = [&](glm::vec2 p, int radius, Rgb8 colour) {
    for (int dy = -radius; dy <= radius; ++dy)
      for (int dx = -radius; dx <= radius; ++dx) {
        const int x = int(p.x) + dx, y = int(p.y) + dy;
        if (image.contains(x, y)) image(x, y) = colour;
      }
  };
  for (const Region& region : segmentation.regions) {
    for (glm::vec2 p : region.key_rib_seeds) dot(p, 2, Rgb8(30, 60, 220));
    dot(region.backbone_seed, 3, Rgb8(220, 30, 30));
  }
  return image;
}

}  // namespace relievo
