#include "view/canvas_fit.h"

#include <glm/gtc/matrix_transform.hpp>

namespace relievo::view {

CanvasFit fit_canvas(glm::ivec2 canvas, float aspect) {
  CanvasFit fit;
  const float canvas_aspect = float(canvas.x) / float(canvas.y);
  fit.scale = aspect > canvas_aspect ? glm::vec2(canvas_aspect / aspect, 1.0f)
                                     : glm::vec2(1.0f, aspect / canvas_aspect);
  glm::mat4 m = glm::scale(glm::mat4(1.0f), glm::vec3(fit.scale, 1.0f));
  m = glm::translate(m, glm::vec3(-1.0f, 1.0f, 0.0f));
  fit.canvas_to_clip = glm::scale(m, glm::vec3(2.0f / float(canvas.x), -2.0f / float(canvas.y), 1.0f));
  return fit;
}

glm::vec2 CanvasFit::canvas_point(glm::vec2 local, glm::vec2 size) const {
  const glm::vec4 clip(2.0f * local.x / size.x - 1.0f, 1.0f - 2.0f * local.y / size.y, 0.0f, 1.0f);
  return glm::vec2(glm::inverse(canvas_to_clip) * clip);
}

float CanvasFit::canvas_per_pixel(glm::vec2 size) const {
  // One viewport pixel spans 2 / size.x in clip x; the matrix's x scale is clip units per canvas pixel.
  return 2.0f / size.x / canvas_to_clip[0][0];
}

}  // namespace relievo::view
