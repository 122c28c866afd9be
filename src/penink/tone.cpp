#include "penink/tone.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/png.h"
#include "core/srgb.h"

namespace relievo {

namespace {

// The light amount of the given lights at view-space point p with unit normal n.
float light_amount(const ToneParams& params, glm::vec3 p, glm::vec3 n) {
  float lambert = 0.0f;
  for (const ToneLight& light : params.lights) {
    const glm::vec3 to_light = light.directional ? glm::normalize(light.vector) : glm::normalize(light.vector - p);
    lambert += std::max(0.0f, glm::dot(n, to_light));
  }
  return params.ambient + params.diffuse * std::min(1.0f, lambert);
}

}  // namespace

Image<float> read_environment(const std::filesystem::path& path) {
  const Image<Rgba8> image = read_png_rgba(path);
  Image<float> result(image.width, image.height);
  for (size_t i = 0; i < image.pixels.size(); ++i) {
    const Rgba8 c = image.pixels[i];
    result.pixels[i] = luminance(srgb_decode(glm::vec3(c.r, c.g, c.b) / 255.0f));
  }
  return result;
}

float environment_luminance(const Image<float>& environment, glm::vec3 d) {
  const float pi = std::numbers::pi_v<float>;
  const float longitude = std::atan2(d.x, -d.z), latitude = std::asin(std::clamp(d.y, -1.0f, 1.0f));
  const glm::vec2 p((0.5f + longitude / (2.0f * pi)) * float(environment.width),
                    (0.5f - latitude / pi) * float(environment.height));
  return sample_bilinear(environment, p);
}

Image<float> target_tone(const Canvas& canvas, const Camera& camera, const ToneParams& params) {
  const int w = canvas.width, h = canvas.height;
  Image<float> tone(w, h, 0.0f);
  const glm::mat4 projection = camera.projection();
  const float ray_x = 1.0f / projection[0][0], ray_y = 1.0f / projection[1][1];
  const glm::mat3 to_model = glm::transpose(glm::mat3(camera.view()));
  const bool environment = !params.environment.empty();
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (!canvas.covered(x, y)) continue;
      if (params.constant) {
        tone(x, y) = std::clamp(*params.constant, 0.0f, 1.0f);
        continue;
      }
      const glm::vec3 n = canvas.normal(x, y);
      float amount = canvas.shade(x, y).r;
      if (!params.lights.empty()) {
        const float d = canvas.depth(x, y);
        const float ndc_x = 2.0f * (float(x) + 0.5f) / float(w) - 1.0f;
        const float ndc_y = 1.0f - 2.0f * (float(y) + 0.5f) / float(h);
        amount = light_amount(params, glm::vec3(ndc_x * ray_x * d, ndc_y * ray_y * d, -d), n);
      }
      if (environment)
        amount = (1.0f - params.environment_weight) * amount +
                 params.environment_weight * environment_luminance(params.environment, to_model * n);
      const float albedo = params.texture ? luminance(canvas.albedo(x, y)) : 1.0f;
      tone(x, y) = 1.0f - srgb_encode(std::clamp(albedo * amount, 0.0f, 1.0f));
    }
  return tone;
}

}  // namespace relievo
