// PlanarStrokeRenderer (mode 4): the planar strokes as textured quads on the canvas (the adaptive-stylization
// paper's §4.1.2.3 render), instanced, alpha-blended in painter's order (heaviest first, as the painters'
// outside-in order of the volumetric paper).
#pragma once

#include <filesystem>
#include <glm/glm.hpp>
#include <memory>
#include <span>

#include "strokes/stroke.h"
#include "view/gl_objects.h"

namespace relievo::view {

class ShaderProgram;

class PlanarStrokeRenderer {
 public:
  /// @throws GlError when the shaders do not build.
  explicit PlanarStrokeRenderer(const std::filesystem::path& shader_directory);
  ~PlanarStrokeRenderer();

  /// Uploads strokes painted on a canvas of `canvas` pixels (width, height).
  void set_strokes(std::span<const Stroke> strokes, glm::ivec2 canvas);
  bool ready() const { return canvas_.x > 0; }
  size_t stroke_count() const { return count_; }

  /// Draws the canvas (in `canvas_color`, linear RGB) fitted into a viewport of `aspect`, then the strokes.
  void draw(float aspect, glm::vec3 canvas_color);

 private:
  std::unique_ptr<ShaderProgram> program_;
  VertexArray vertex_array_;
  Buffer corners_, instances_;
  Texture brush_;
  glm::ivec2 canvas_{0};
  size_t count_ = 0;
};

}  // namespace relievo::view
