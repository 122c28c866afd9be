// LineartRenderer (mode 5): the line drawing as a textured quad fitted into the viewport (as the planar
// strokes' canvas), the LIC image under it on demand, and an overlay of coloured lines and triangles over
// it — the region boundaries, backbones, seed markers and the stroke being drawn (lineart_overlay).
#pragma once

#include <filesystem>
#include <glm/glm.hpp>
#include <memory>
#include <vector>

#include "core/image.h"
#include "lineart/segmentation.h"
#include "view/gl_objects.h"

namespace relievo::view {

class ShaderProgram;

struct OverlayVertex {
  glm::vec2 position{0.0f};  ///< canvas pixels
  glm::vec4 color{1.0f};     ///< display-encoded RGB, alpha
};

/// Geometry over the drawing: `lines` in pairs (GL_LINES), `triangles` in threes.
struct LineartOverlay {
  std::vector<OverlayVertex> lines, triangles;
};

/// The overlay of a segmentation: every region's boundary polygon (dark blue), the backbones (green),
/// each backbone seed as a red diamond and each key-rib seed as a smaller blue one `marker` canvas
/// pixels across, and the stroke being drawn (orange).
LineartOverlay lineart_overlay(const Segmentation& segmentation,
                               const std::vector<std::vector<glm::vec2>>& backbones,
                               const std::vector<glm::vec2>& stroke, float marker);

class LineartRenderer {
 public:
  /// @throws GlError when the shaders do not build.
  explicit LineartRenderer(const std::filesystem::path& shader_directory);
  ~LineartRenderer();

  /// Uploads the drawing (grey, 0 = ink) and its LIC image (empty: none; else the drawing's size).
  void set_images(const Image<float>& drawing, const Image<float>& lic);
  void set_overlay(const LineartOverlay& overlay);
  bool ready() const { return canvas_.x > 0; }
  bool has_lic() const { return has_lic_; }
  glm::ivec2 canvas() const { return canvas_; }

  /// Draws the drawing fitted into a viewport of `aspect` (width / height), over the LIC image when
  /// `show_lic`, and the overlay over it when `show_overlay`.
  void draw(float aspect, bool show_lic, bool show_overlay);

 private:
  std::unique_ptr<ShaderProgram> image_program_, overlay_program_;
  VertexArray quad_array_, overlay_array_;
  Buffer overlay_buffer_;
  Texture drawing_, lic_;
  glm::ivec2 canvas_{0};
  bool has_lic_ = false;
  size_t line_vertices_ = 0, triangle_vertices_ = 0;
};

}  // namespace relievo::view
