#include "view/planar_stroke_renderer.h"

#include <algorithm>
#include <cstddef>
#include <numeric>
#include <vector>

#include "compose/srgb.h"
#include "view/brush_texture.h"
#include "view/canvas_fit.h"
#include "view/shader_program.h"
#include "view/textures.h"

namespace relievo::view {

namespace {

struct Instance {
  glm::vec2 center;
  glm::vec2 direction;
  glm::vec2 half_size;
  glm::vec3 color;
};

}  // namespace

PlanarStrokeRenderer::PlanarStrokeRenderer(const std::filesystem::path& shader_directory)
    : program_(
          std::make_unique<ShaderProgram>("planar_stroke.vert", "planar_stroke.frag", shader_directory)) {
  upload_texture(brush_, brush_texture());
  const glm::vec2 corners[4] = {{-1, -1}, {1, -1}, {-1, 1}, {1, 1}};
  glBindVertexArray(vertex_array_.get());
  glBindBuffer(GL_ARRAY_BUFFER, corners_.get());
  glBufferData(GL_ARRAY_BUFFER, sizeof corners, corners, GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, sizeof(glm::vec2), nullptr);
  glBindBuffer(GL_ARRAY_BUFFER, instances_.get());
  const auto field = [](GLuint location, int components, size_t offset) {
    glEnableVertexAttribArray(location);
    glVertexAttribPointer(location, components, GL_FLOAT, GL_FALSE, sizeof(Instance),
                          reinterpret_cast<void*>(offset));
    glVertexAttribDivisor(location, 1);
  };
  field(1, 2, offsetof(Instance, center));
  field(2, 2, offsetof(Instance, direction));
  field(3, 2, offsetof(Instance, half_size));
  field(4, 3, offsetof(Instance, color));
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  check_gl("creating the planar stroke renderer");
}

PlanarStrokeRenderer::~PlanarStrokeRenderer() = default;

void PlanarStrokeRenderer::set_strokes(std::span<const Stroke> strokes, glm::ivec2 canvas) {
  std::vector<uint32_t> order(strokes.size());
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(),
                   [&](uint32_t a, uint32_t b) { return strokes[a].weight > strokes[b].weight; });
  std::vector<Instance> instances;
  instances.reserve(strokes.size());
  for (const uint32_t i : order) {
    const Stroke& s = strokes[i];
    // The footprint is length·size by width·size; a minimum keeps hair-thin strokes visible.
    const glm::vec2 half = 0.5f * glm::max(glm::vec2(s.length_px(), s.width_px()), glm::vec2(1.0f));
    instances.push_back({s.position, s.direction, half, s.color});
  }
  glBindBuffer(GL_ARRAY_BUFFER, instances_.get());
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(instances.size() * sizeof(Instance)), instances.data(),
               GL_STATIC_DRAW);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  check_gl("uploading " + std::to_string(instances.size()) + " strokes");
  canvas_ = canvas;
  count_ = instances.size();
}

void PlanarStrokeRenderer::draw(float aspect, glm::vec3 canvas_color) {
  if (!ready()) return;
  // Fit the canvas into the viewport, centred: canvas pixels → clip space, y down.
  const CanvasFit fit = fit_canvas(canvas_, aspect);
  const glm::vec2 scale = fit.scale;

  // The canvas itself: a scissored clear in its colour.
  GLint viewport[4];
  glGetIntegerv(GL_VIEWPORT, viewport);
  const glm::vec2 size{float(viewport[2]), float(viewport[3])};
  const glm::vec2 inner = size * scale, origin = glm::vec2(viewport[0], viewport[1]) + 0.5f * (size - inner);
  glEnable(GL_SCISSOR_TEST);
  glScissor(GLint(origin.x), GLint(origin.y), GLsizei(inner.x + 0.5f), GLsizei(inner.y + 0.5f));
  const glm::vec3 c = srgb_encode(canvas_color);
  glClearColor(c.r, c.g, c.b, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);

  ShaderProgram& p = *program_;
  p.use();
  p.set("u_canvas_to_clip", fit.canvas_to_clip);
  p.set("u_brush", 0);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, brush_.get());
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glBindVertexArray(vertex_array_.get());
  glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, GLsizei(count_));
  glBindVertexArray(0);
  glDisable(GL_BLEND);
}

}  // namespace relievo::view
