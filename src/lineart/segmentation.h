// Segmentation (§5): the image split into regions of coherent principal directions, each to be drawn by
// one fishbone of quasi-parallel hatches. The automatic initial partition cuts the covered pixels along
// silhouettes and depth discontinuities (the canvas's silhouette pixels), creases (neighbouring normals
// apart by more than an angle) and direction-coherence boundaries (neighbouring filtered maximum
// directions apart by more than an angle); pieces smaller than a minimum area are absorbed by their
// neighbours. The partition is written as segments.json (boundary polygon, backbone seed and key-rib
// seeds per region) for an artist to edit and read back.
#pragma once

#include <filesystem>
#include <glm/glm.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/image.h"
#include "core/png.h"
#include "lineart/frame_buffer.h"

namespace relievo {

struct Region {
  std::vector<glm::vec2> boundary;       ///< outer boundary polygon, pixels
  glm::vec2 backbone_seed{0.0f};         ///< where the backbone starts
  std::vector<glm::vec2> key_rib_seeds;  ///< points whose nearest backbone samples get key-ribs
  size_t area = 0;                       ///< pixels
};

struct Segmentation {
  Image<int32_t> labels;  ///< region index per pixel, −1 where no region is
  std::vector<Region> regions;
};

struct SegmentParams {
  float crease_degrees = 50.0f;     ///< normals of 4-neighbours further apart than this cut regions
  float coherence_degrees = 30.0f;  ///< filtered maximum directions further apart than this cut regions
  float min_coherence = 0.5f;       ///< pixels whose direction coherence is below this (umbilic, noisy)
                                    ///< do not cut by direction
  float seed_coherence = 0.0f;      ///< backbone seeds go to the deepest pixel of at least this coherence
  size_t min_area = 400;            ///< pieces below this many pixels join a neighbour
  float simplify = 0.75f;           ///< boundary polygon tolerance, pixels
};

/// The automatic partition. @param max_field   the filtered maximum-direction field
/// @param coherence  its coherence (filter_directions)
Segmentation segment_image(const EnhancedFrameBuffer& frame, const Image<glm::vec2>& max_field,
                           const Image<float>& coherence, const SegmentParams& params = {});

/// Splits off the pixels of regions that `reached` leaves at 0 (e.g. those no hatch of the region's
/// fishbone comes near) as new regions, appended: each 4-connected piece of at least min_area pixels,
/// with its backbone seed at its deepest pixel of at least `seed_coherence` (any deepest pixel where it
/// has none). Areas are recomputed, boundary polygons are not (trace_boundaries). Returns the number
/// of regions added.
size_t split_unreached(const Image<uint8_t>& reached, const Image<float>& coherence, float seed_coherence,
                       size_t min_area, Segmentation* segmentation);

/// Recounts every region's area from the labels.
void count_areas(Segmentation* segmentation);

/// The centre of the pixel of label `region` farthest (chamfer distance) from every pixel of another
/// label, the image border counting as another; (−1, −1) when no pixel has that label.
glm::vec2 deepest_pixel(const Image<int32_t>& labels, int32_t region);

/// Recomputes every region's boundary polygon from the labels (Douglas–Peucker tolerance `simplify`).
void trace_boundaries(float simplify, Segmentation* segmentation);

/// {"width", "height", "regions": [{"id", "area", "boundary": [[x, y], …], "backbone_seed": [x, y],
///  "key_rib_seeds": [[x, y], …]}]}.
nlohmann::json segments_json(const Segmentation& segmentation, int width, int height);

/// An edited partition as segments.json holds it, before it meets a frame buffer.
struct SegmentsFile {
  int width = 0, height = 0;    ///< the canvas size the polygons were drawn on, pixels
  std::vector<Region> regions;  ///< polygons and seeds (areas are not read)
  std::string source;           ///< where it came from (a path), for messages
};

/// Parses segments_json's layout (unknown members are ignored).
/// @throws InputError naming `source` for a document that is not an object with integer width and height
///         and a regions list, a polygon with fewer than three finite points, a missing or malformed seed.
SegmentsFile parse_segments(const nlohmann::json& doc, const std::string& source);

/// Reads and parses a segments file. @throws InputError naming the file for malformed JSON or layout,
///         IoError when it cannot be read.
SegmentsFile read_segments_file(const std::filesystem::path& path);

/// The partition of an edited file over a frame: each region's polygon is filled (polygon_labels) into
/// the labels, areas counted.
/// @throws InputError naming the file's source for a size other than the frame's or a seed outside its
///         region.
Segmentation edited_segmentation(const SegmentsFile& file, const EnhancedFrameBuffer& frame);

/// edited_segmentation(read_segments_file(path), frame).
Segmentation read_segments(const std::filesystem::path& path, const EnhancedFrameBuffer& frame);

/// The labels of the regions' polygons: each filled even-odd at pixel centres over the pixels
/// `object_id` covers (not kBackground), later regions over earlier ones; −1 elsewhere.
Image<int32_t> polygon_labels(const std::vector<Region>& regions, const Image<int32_t>& object_id);

/// Drops the key-rib seeds that the regions' polygons, as read back, would place outside their region
/// (near a boundary the simplified polygon may cut a few pixels off).
void keep_seeds_inside(const EnhancedFrameBuffer& frame, Segmentation* segmentation);

/// A picture of the partition: each region in its own light colour, boundaries dark, backbone seeds
/// as red and key-rib seeds as blue dots, background white.
Image<Rgb8> segments_image(const Segmentation& segmentation);

}  // namespace relievo
