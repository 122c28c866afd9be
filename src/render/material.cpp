#include "render/material.h"

namespace relievo {

MaterialPreset material_preset(Style style) {
  MaterialPreset p;
  switch (style) {
    case Style::oil:
    case Style::knife:
      p.shading = {0.25f, 0.75f, 0.45f, 60.0f, 0.0f};
      p.pbr_roughness = 0.3f;
      break;
    case Style::clay:
      p.shading = {0.3f, 0.7f, 0.04f, 8.0f, 0.0f};
      p.tint = {0.62f, 0.36f, 0.22f};
      p.tint_amount = 0.8f;
      p.pbr_roughness = 0.9f;
      break;
    case Style::bronze:
      p.shading = {0.2f, 0.6f, 0.8f, 30.0f, 1.0f};
      p.tint = {0.45f, 0.26f, 0.09f};
      p.tint_amount = 0.9f;
      p.pbr_metallic = 1.0f;
      p.pbr_roughness = 0.35f;
      break;
    case Style::stone:
      p.shading = {0.3f, 0.7f, 0.1f, 12.0f, 0.0f};
      p.tint = {0.42f, 0.40f, 0.37f};
      p.tint_amount = 0.85f;
      p.pbr_roughness = 0.95f;
      break;
  }
  return p;
}

}  // namespace relievo
