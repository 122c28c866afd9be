// The target tone T(x, y) of the pen-and-ink drawing (Winkenbach & Salesin 1996, §3.1 and §4.1): the ink
// coverage in [0, 1] (0 white paper, 1 solid black) each canvas pixel should read as. It is the darkness
// of the lit appearance: the canvas albedo (texture luminance), lit by one or more lights, optionally by
// an environment map looked up by the surface normal (Fig. 5), or a flat tone.
#pragma once

#include <glm/glm.hpp>

#include <filesystem>
#include <optional>
#include <vector>

#include "canvas/camera.h"
#include "canvas/canvas.h"
#include "core/image.h"

namespace relievo {

/// One light, in view space (camera units).
struct ToneLight {
  glm::vec3 vector{0.0f};    ///< position, or with `directional` the direction toward the light
  bool directional = false;
};

struct ToneParams {
  std::optional<float> constant;  ///< a flat target tone in [0, 1] everywhere on the model (Fig. 2)
  std::vector<ToneLight> lights;  ///< empty: the canvas's own shade (its light)
  float ambient = 0.25f;          ///< with lights: ambient term of the light amount, [0, 1]
  float diffuse = 0.75f;          ///< with lights: weight of Σ max(0, n·l), the sum clamped to 1
  bool texture = true;            ///< darken by the albedo (texture) luminance; false: white albedo
  Image<float> environment;       ///< optional equirectangular luminance (linear), row 0 at +y (up)
  float environment_weight = 0.5f;  ///< share of the light amount the environment gives, [0, 1]
};

/// The luminance (linear, Rec. 709 weights) of an equirectangular PNG or JPEG.
/// @throws InputError for a missing or undecodable image; IoError when unreadable.
Image<float> read_environment(const std::filesystem::path& path);

/// The environment's luminance seen along the model-space unit direction d (longitude atan2(d.x, -d.z)
/// across the width, latitude asin(d.y) down the height), bilinear.
float environment_luminance(const Image<float>& environment, glm::vec3 d);

/// T per canvas pixel (0 on the background): 1 − sRGB(albedo luminance × light amount) — the darkness
/// of the lit appearance as it reads on screen — or the constant. The light amount is canvas.shade
/// without lights, else ambient + diffuse·min(1, Σ max(0, n·l_k)); an environment mixes in as
/// (1 − w)·amount + w·E(n), n turned back into model space.
Image<float> target_tone(const Canvas& canvas, const Camera& camera, const ToneParams& params);

}  // namespace relievo
