#include "view/lineart_renderer.h"

#include <cstddef>

#include "view/canvas_fit.h"
#include "view/shader_program.h"
#include "view/textures.h"

namespace relievo::view {

namespace {

const glm::vec4 kBoundary(0.12f, 0.22f, 0.62f, 0.85f), kBackbone(0.05f, 0.55f, 0.2f, 0.85f),
    kBackboneSeed(0.85f, 0.08f, 0.08f, 1.0f), kKeySeed(0.1f, 0.35f, 0.95f, 1.0f),
    kStroke(1.0f, 0.5f, 0.0f, 1.0f);

void add_polyline(const std::vector<glm::vec2>& points, bool closed, glm::vec4 color,
                  std::vector<OverlayVertex>* lines) {
  const size_t n = points.size();
  if (n < 2) return;
  for (size_t i = 0; i + 1 < n + (closed ? 1 : 0); ++i) {
    lines->push_back({points[i], color});
    lines->push_back({points[(i + 1) % n], color});
  }
}

void add_diamond(glm::vec2 centre, float radius, glm::vec4 color, std::vector<OverlayVertex>* triangles) {
  const glm::vec2 corners[4] = {{radius, 0.0f}, {0.0f, radius}, {-radius, 0.0f}, {0.0f, -radius}};
  for (int i = 0; i < 4; ++i) {
    triangles->push_back({centre, color});
    triangles->push_back({centre + corners[i], color});
    triangles->push_back({centre + corners[(i + 1) % 4], color});
  }
}

}  // namespace

LineartOverlay lineart_overlay(const Segmentation& segmentation,
                               const std::vector<std::vector<glm::vec2>>& backbones,
                               const std::vector<glm::vec2>& stroke, float marker) {
  LineartOverlay overlay;
  for (const Region& region : segmentation.regions)
    add_polyline(region.boundary, true, kBoundary, &overlay.lines);
  for (const std::vector<glm::vec2>& backbone : backbones)
    add_polyline(backbone, false, kBackbone, &overlay.lines);
  add_polyline(stroke, false, kStroke, &overlay.lines);
  // Dark rims first, so each marker stands out on ink and on paper alike.
  for (const Region& region : segmentation.regions) {
    for (glm::vec2 p : region.key_rib_seeds) {
      add_diamond(p, 0.45f * marker + 1.0f, glm::vec4(0.0f, 0.0f, 0.0f, 0.8f), &overlay.triangles);
      add_diamond(p, 0.45f * marker, kKeySeed, &overlay.triangles);
    }
    add_diamond(region.backbone_seed, 0.7f * marker + 1.0f, glm::vec4(0.0f, 0.0f, 0.0f, 0.8f),
                &overlay.triangles);
    add_diamond(region.backbone_seed, 0.7f * marker, kBackboneSeed, &overlay.triangles);
  }
  return overlay;
}

LineartRenderer::LineartRenderer(const std::filesystem::path& shader_directory)
    : image_program_(std::make_unique<ShaderProgram>("lineart.vert", "lineart.frag", shader_directory)),
      overlay_program_(std::make_unique<ShaderProgram>("overlay.vert", "overlay.frag", shader_directory)) {
  glBindVertexArray(overlay_array_.get());
  glBindBuffer(GL_ARRAY_BUFFER, overlay_buffer_.get());
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, sizeof(OverlayVertex),
                        reinterpret_cast<void*>(offsetof(OverlayVertex, position)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, sizeof(OverlayVertex),
                        reinterpret_cast<void*>(offsetof(OverlayVertex, color)));
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  check_gl("creating the line-art renderer");
}

LineartRenderer::~LineartRenderer() = default;

void LineartRenderer::set_images(const Image<float>& drawing, const Image<float>& lic) {
  upload_texture(drawing_, drawing);
  has_lic_ = !lic.empty() && lic.width == drawing.width && lic.height == drawing.height;
  if (has_lic_) upload_texture(lic_, lic);
  canvas_ = {drawing.width, drawing.height};
}

void LineartRenderer::set_overlay(const LineartOverlay& overlay) {
  std::vector<OverlayVertex> vertices = overlay.lines;
  vertices.insert(vertices.end(), overlay.triangles.begin(), overlay.triangles.end());
  glBindBuffer(GL_ARRAY_BUFFER, overlay_buffer_.get());
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(vertices.size() * sizeof(OverlayVertex)), vertices.data(),
               GL_DYNAMIC_DRAW);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  line_vertices_ = overlay.lines.size();
  triangle_vertices_ = overlay.triangles.size();
  check_gl("uploading the line-art overlay");
}

void LineartRenderer::draw(float aspect, bool show_lic, bool show_overlay) {
  if (!ready()) return;
  const CanvasFit fit = fit_canvas(canvas_, aspect);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  ShaderProgram& image = *image_program_;
  image.use();
  image.set("u_canvas_to_clip", fit.canvas_to_clip);
  image.set("u_canvas_size", glm::vec2(canvas_));
  image.set("u_drawing", 0);
  image.set("u_lic", 1);
  image.set("u_show_lic", show_lic && has_lic_ ? 1 : 0);
  image.set("u_lic_dark", glm::vec3(0.3f, 0.42f, 0.72f));
  image.set("u_lic_strength", 0.55f);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, drawing_.get());
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, has_lic_ ? lic_.get() : drawing_.get());
  glBindVertexArray(quad_array_.get());
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  glActiveTexture(GL_TEXTURE0);
  if (show_overlay && line_vertices_ + triangle_vertices_ > 0) {
    overlay_program_->use();
    overlay_program_->set("u_canvas_to_clip", fit.canvas_to_clip);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glBindVertexArray(overlay_array_.get());
    glDrawArrays(GL_LINES, 0, GLsizei(line_vertices_));
    glDrawArrays(GL_TRIANGLES, GLsizei(line_vertices_), GLsizei(triangle_vertices_));
    glDisable(GL_BLEND);
  }
  glBindVertexArray(0);
}

}  // namespace relievo::view
