// Material presets of the four styles (volumetric-strokes.txt §4: oil glossy, clay matte, bronze metallic,
// stone rough): the shading parameters of the CPU preview and the viewer (render/shading.h), the albedo
// tint a style lays over the stroke colours, and the glTF PBR metallic-roughness values of the export.
#pragma once

#include <glm/glm.hpp>

#include "relief/style.h"
#include "render/shading.h"

namespace relievo {

struct MaterialPreset {
  Material shading;            ///< Lambert + Blinn-Phong (preview, viewer)
  glm::vec3 tint{1.0f};        ///< linear RGB the albedo is pulled toward
  float tint_amount = 0.0f;    ///< 0 keeps the stroke colours, 1 replaces them by the tint
  float pbr_metallic = 0.0f;   ///< glTF metallicFactor
  float pbr_roughness = 0.5f;  ///< glTF roughnessFactor
};

/// The built-in preset of a style: oil glossy (strong narrow highlights, colours kept), clay matte
/// (almost no highlight, a terracotta tint), bronze metallic (tinted highlights, bronze colour), stone
/// rough (broad faint highlights, grey).
MaterialPreset material_preset(Style style);

/// The albedo of a stroke colour under a preset: mix(color, tint, tint_amount), linear RGB.
inline glm::vec3 styled_albedo(const MaterialPreset& preset, glm::vec3 color) {
  return glm::mix(color, preset.tint, preset.tint_amount);
}

}  // namespace relievo
