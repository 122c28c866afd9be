// ReliefRenderer (mode 2): the baked relief maps on a canvas quad, relief-mapped in relief space with the
// point light of ReliefSettings (shaders/relief.vert, relief.frag). Self-shadowing is a pass of its own
// (relief_shadow.*) at map resolution into a visibility texture, run again only when the light, the maps
// or the shadow settings change, so a still light costs nothing per frame. While the light moves (a new
// light two frames running) the pass runs on a coarse grid of at most 256 texels a side; the first frame
// the light holds still it runs at full resolution, where it equals the CPU preview's shadows.
#pragma once

#include <filesystem>
#include <glm/glm.hpp>
#include <memory>

#include "core/image.h"
#include "core/png.h"
#include "render/material.h"
#include "view/frame_times.h"
#include "view/gl_objects.h"
#include "view/orbit_camera.h"

namespace relievo::view {

class ShaderProgram;

/// The maps the renderer shows; all three the same W×H, origin top-left (image rows), relief space
/// x right, y up, canvas width = 1. Normals and albedo stay in their 8-bit file encodings (compose/bake.h):
/// the shader decodes them exactly as the CPU preview does, and 8-bit textures sample fastest.
struct ReliefImages {
  Image<float> height;  ///< relief units, >= 0
  Image<Rgba8> normal;  ///< n = normalize(rgb / 255 · 2 − 1), relief space (z out of the canvas)
  Image<Rgba8> albedo;  ///< sRGB-encoded colour
};

struct ReliefSettings {
  glm::vec3 light{-0.1f, 1.0f, 0.6f};  ///< point light, relief space (canvas width = 1)
  Material material = material_preset(Style::oil).shading;
  bool self_shadowing = true;
  int linear_min = 2;    ///< linear-search steps at least (straight down, no travel)
  int linear_max = 64;   ///< ... and at most (grazing)
  int binary_steps = 6;  ///< refinement steps
  int shadow_max = 256;  ///< shadow-march steps at most, one per texel crossed (the CPU preview's bound)
  glm::vec3 background{0.16f, 0.16f, 0.17f};  ///< outside the canvas, linear RGB
};

class ReliefRenderer {
 public:
  /// @throws GlError when the shaders do not build.
  explicit ReliefRenderer(const std::filesystem::path& shader_directory);
  ~ReliefRenderer();

  /// Replaces the maps. @throws InputError when they are empty or their sizes differ.
  void upload(const ReliefImages& images);
  bool ready() const { return size_.x > 0; }
  /// The canvas size in relief units: (1, H / W).
  glm::vec2 extent() const { return extent_; }
  /// The largest height of the maps, relief units.
  float top() const { return top_; }
  /// Draws into the bound framebuffer (viewport already set).
  void draw(const OrbitCamera& camera, float aspect, const ReliefSettings& settings);
  /// Shadow passes run so far, at full and at coarse resolution.
  size_t shadow_passes() const { return fine_.passes; }
  size_t coarse_shadow_passes() const { return coarse_.passes; }
  /// With timing on, every shadow pass is finished (glFinish) before and after it and timed, wall clock
  /// and process CPU: for automated runs, which finish every frame anyway. Off by default.
  void set_timing(bool on) { timing_ = on; }
  /// The timed shadow passes, at full and at coarse resolution, milliseconds.
  const FrameTimes& shadow_pass_times() const { return fine_.times; }
  const FrameTimes& coarse_shadow_pass_times() const { return coarse_.times; }

 private:
  /// A visibility texture and its framebuffer.
  struct ShadowLayer {
    Texture texture;
    Framebuffer framebuffer;
    glm::ivec2 size{0};
    glm::vec4 key{-1.0f};  ///< light and step bound it holds; w < 0 = stale
    size_t passes = 0;
    FrameTimes times;  ///< of its passes, when timing is on
  };
  void allocate(ShadowLayer* layer, glm::ivec2 size);
  /// The layer to read this frame, brought up to date.
  const ShadowLayer& update_shadows(const ReliefSettings& settings);
  void render_shadows(ShadowLayer* layer, glm::vec4 key);
  void bind_maps(const Texture& shadow) const;

  std::unique_ptr<ShaderProgram> program_, shadow_program_;
  VertexArray vertex_array_;
  Buffer vertices_;
  Texture height_, normal_, albedo_, height_max_;
  int max_level_ = 0;  ///< coarsest level of height_max_
  ShadowLayer fine_, coarse_;
  glm::vec4 last_key_{-1.0f};       ///< the light of the previous frame
  VertexArray empty_vertex_array_;  ///< the shadow pass makes its triangle from gl_VertexID
  glm::ivec2 size_{0};
  glm::vec2 extent_{1.0f};
  float top_ = 0.0f;
  bool timing_ = false;
};

/// The orthographic top view that shows the whole canvas of `extent` in a viewport of `aspect` (w / h),
/// with the eye above a relief `top` high.
OrbitCamera relief_camera(glm::vec2 extent, float aspect, float top = 0.0f);

/// Where the cursor's ray meets the canvas plane z = `plane_z`; the camera's target when it misses.
glm::vec2 point_on_canvas(const OrbitCamera& camera, glm::vec2 pixel, glm::vec2 viewport,
                          float plane_z = 0.0f);

}  // namespace relievo::view
