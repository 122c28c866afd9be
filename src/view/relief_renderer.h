// ReliefRenderer (mode 2): the baked relief maps on a canvas quad, relief-mapped in relief space with the
// point light of ReliefSettings (shaders/relief.vert, relief.frag). Self-shadowing is a pass of its own
// (relief_shadow.*) at map resolution into a visibility texture, run again only when the light, the maps
// or the shadow settings change, so a still light costs nothing per frame. It marches the CPU preview's
// soft light (render/shading.h formula 2b, with ReliefSettings::light_size) through the low-pass pyramid
// of the height map, built on the CPU by render/shadow_march.h and uploaded with the skip bounds of
// view/height_pyramid.h. While the light moves (a new light two frames running) the pass runs on a coarse
// grid of at most 256 texels a side; the first frame the light holds still it runs at full resolution,
// where it equals the CPU preview's shadows.
#pragma once

#include <filesystem>
#include <glm/glm.hpp>
#include <memory>
#include <vector>

#include "core/image.h"
#include "core/png.h"
#include "render/material.h"
#include "render/preview.h"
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
  /// The light's angular radius as a slope (tan, ≥ 0; shading.h formula 2b): the preview's soft light by
  /// default; 0 = a point light (formula 2).
  float light_size = PreviewParams{}.light_size;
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
  /// The full-resolution visibility of `settings`' light and shadow settings at every map texel centre (1
  /// lit, 0 shadowed; 1 where the texel faces away from the light), image rows top-down: what the relief
  /// pass shades with, read back from the GPU. With skip = false the march tests every sample instead of
  /// skipping through the bounds (the reference the skipping must equal). @throws GlError before upload().
  Image<float> shadow_visibility(const ReliefSettings& settings, bool skip = true);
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
  /// What a shadow pass depends on besides the maps.
  struct ShadowKey {
    glm::vec3 light{0.0f};
    int shadow_max = 0;  ///< 0: none (stale)
    float light_size = 0.0f;
    bool operator==(const ShadowKey&) const = default;
  };
  /// A visibility texture and its framebuffer.
  struct ShadowLayer {
    Texture texture;
    Framebuffer framebuffer;
    glm::ivec2 size{0};
    ShadowKey key;  ///< the shadow it holds
    size_t passes = 0;
    FrameTimes times;  ///< of its passes, when timing is on
  };
  void allocate(ShadowLayer* layer, glm::ivec2 size);
  /// The layer to read this frame, brought up to date.
  const ShadowLayer& update_shadows(const ReliefSettings& settings);
  static ShadowKey shadow_key(const ReliefSettings& settings);
  void render_shadows(ShadowLayer* layer, const ShadowKey& key, bool skip = true);
  /// Uploads the skip bounds for the low-pass levels a light of `light_size` reads, unless they are up.
  void update_bounds(float light_size);
  void bind_maps(const Texture& shadow) const;

  std::unique_ptr<ShaderProgram> program_, shadow_program_, point_shadow_program_;
  VertexArray vertex_array_;
  Buffer vertices_;
  Texture height_, normal_, albedo_, low_pass_, height_max_;
  std::vector<Image<float>> low_pass_levels_;  ///< the map's low-pass pyramid, every level it has room for
  glm::vec2 low_pass_texels_{0.0f};            ///< level-0 size of low_pass_ (view/height_pyramid.h)
  int bound_levels_ = 0;                       ///< low-pass levels height_max_ bounds (its layers)
  int max_level_ = 0;                          ///< coarsest mip level of the bounds (height_max_ holds
                                               ///< mip levels 1 … max_level_ as its levels 0, 1, …)
  ShadowLayer fine_, coarse_;
  ShadowKey last_key_;              ///< the shadow of the previous frame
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
