// bake: turns a composed relief into the relief maps a relief-mapping renderer reads (volumetric-strokes.txt
// §4): a 16-bit height map, a tangent-space normal map and an albedo map, all W×H, origin top-left.
//
// Height map (height.png, 16-bit grey):
//   value = round(clamp(h / height_scale, 0, 1) · 65535),   h in relief units (canvas width = 1)
//   decode: h = value / 65535 · height_scale.
//   height_scale = the field's maximum height (1 when the field is flat), recorded in ReliefMaps and in
//   report.json ("maps.height_scale"), so 65535 ↔ height_scale relief units.
//
// Normal map (normal.png, 8-bit RGB, tangent space: +x = texture right = relief +x, +y = texture up =
// relief +y, +z out of the canvas; the OpenGL / glTF convention). Length-normalised: slopes are measured
// in relief units on both axes, i.e. one texel is `cell` = 1 / W relief units wide, the same units as the
// heights — the displacement a relief-mapping shader uses is height · 1 (no extra depth factor), on a
// canvas quad that is 1 unit wide. With H(i, j) the float height at texel (i, j) (row j down):
//   i− = max(i − 1, 0), i+ = min(i + 1, W − 1), j− = max(j − 1, 0), j+ = min(j + 1, H − 1)
//   dh/dx = (H(i+, j) − H(i−, j)) / ((i+ − i−) · cell)            (0 when i+ = i−)
//   dh/dy = (H(i, j−) − H(i, j+)) / ((j+ − j−) · cell)            (relief y is up, rows go down)
//   n = normalize(−dh/dx, −dh/dy, 1)
//   rgb = round((n + 1) / 2 · 255);   decode: n = normalize(rgb / 255 · 2 − 1)
//
// Albedo map (albedo.png, 8-bit RGB): the top-most paint's linear colour, sRGB-encoded (see srgb.h);
// unpainted canvas carries the canvas colour.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>

#include "compose/compose.h"
#include "core/image.h"
#include "core/png.h"

namespace relievo {

struct BakeParams {
  int resolution = 0;  ///< map width in pixels; 0 = the relief's height-field width (the canvas width by
                       ///< default). Other widths resample the field bilinearly; the map height follows
                       ///< the canvas aspect.
};

struct BakeReport {
  int width = 0, height = 0;  ///< map size, pixels
  float height_scale = 1.0f;  ///< relief units that 65535 stands for
  float height_mean = 0.0f;   ///< mean of the decoded 16-bit heights over painted pixels, relief units
  float height_max = 0.0f;    ///< maximum decoded height, relief units
  size_t painted_pixels = 0;
  double ms = 0.0;
};

struct ReliefMaps {
  Image<uint16_t> height;     ///< 16-bit heights, see the mapping above
  Image<Rgb8> normal;         ///< encoded tangent-space normals
  Image<Rgb8> albedo;         ///< sRGB-encoded albedo
  Image<uint8_t> painted;     ///< 1 where a stroke covers the texel centre
  float height_scale = 1.0f;  ///< relief units for the value 65535
  float cell = 0.0f;          ///< relief units per texel (1 / width)
  float aspect = 0.0f;        ///< canvas height / width
  BakeReport report;

  /// The decoded height of texel (i, j), relief units.
  float height_at(int i, int j) const { return float(height(i, j)) / 65535.0f * height_scale; }
};

/// Bakes the maps. Pure and deterministic; parallel over rows (results independent of thread count).
/// @throws InputError when the relief is empty.
ReliefMaps bake(const Relief& relief, const BakeParams& params = {});

/// The tangent-space normal of a float height field at texel (i, j), by the formula above.
glm::vec3 height_field_normal(const Image<float>& height, float cell, int i, int j);

/// Writes height.png (16-bit), normal.png and albedo.png into folder (atomically, each). Throws IoError.
void write_relief_maps(const ReliefMaps& maps, const std::filesystem::path& folder);

}  // namespace relievo
