// Edits of a segmentation as an artist makes them over the drawing (the line-art paper's interactive
// segmentation and backbone placement, §5–§6): moving a region's backbone seed, adding and removing
// key-rib seeds, and cutting a region in two along a drawn stroke. Positions are canvas pixels (origin
// top-left, pixel (x, y) covers [x, x + 1) × [y, y + 1)). After a cut the labels are those the regions'
// polygons give (polygon_labels), so an edited partition reads back from segments.json as it is.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "core/image.h"
#include "lineart/segmentation.h"

namespace relievo {

/// The region whose label holds p, or −1 (outside the image or on no region).
int32_t region_at(const Segmentation& segmentation, glm::vec2 p);

/// Moves the backbone seed of the region under p to p. Returns that region, or −1 (nothing changed).
int32_t place_backbone_seed(glm::vec2 p, Segmentation* segmentation);

/// Adds a key-rib seed at p to the region under p. Returns that region, or −1 (nothing changed).
int32_t add_key_rib_seed(glm::vec2 p, Segmentation* segmentation);

/// Removes the key-rib seed nearest p, of any region, when it lies within `radius` pixels. Returns its
/// region, or −1 (nothing changed).
int32_t remove_key_rib_seed(glm::vec2 p, float radius, Segmentation* segmentation);

struct CutParams {
  float reach = 8.0f;      ///< the stroke's ends are extended straight by up to this many pixels, so a
                           ///< stroke that stops just short of a boundary still cuts through it
  size_t min_pixels = 16;  ///< neither piece may cover fewer pixels
};

/// Cuts the region the stroke runs over in two along the stroke. The region is the one whose labels hold
/// the most of the stroke's length; the cut is the longest piece of the (extended) stroke inside its
/// polygon between two consecutive crossings of that polygon's boundary, and the polygon's boundary
/// between the crossings, on either side, closes the two pieces. The piece that holds the region's
/// backbone seed keeps the region's index and seed; the other is inserted right after it (regions paint
/// in order, later over earlier, so what lay over the region still does) with its seed at its deepest
/// pixel. Key-rib seeds go with the piece that holds them. Labels are recomputed over `object_id`'s
/// covered pixels (polygon_labels), areas recounted.
/// @return the index of the region cut, or −1 when nothing changed: no region under the stroke, its
///         boundary not crossed twice, or a piece smaller than min_pixels.
int32_t cut_region(const std::vector<glm::vec2>& stroke, const Image<int32_t>& object_id,
                   Segmentation* segmentation, const CutParams& params = {});

}  // namespace relievo
