#include "view/relief_renderer.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <limits>

#include "core/error.h"
#include "core/report.h"
#include "render/shadow_march.h"
#include "view/height_pyramid.h"
#include "view/shader_program.h"
#include "view/textures.h"

namespace relievo::view {

ReliefRenderer::ReliefRenderer(const std::filesystem::path& shader_directory)
    : program_(std::make_unique<ShaderProgram>("relief.vert", "relief.frag", shader_directory)),
      shadow_program_(
          std::make_unique<ShaderProgram>("relief_shadow.vert", "relief_shadow.frag", shader_directory)),
      point_shadow_program_(std::make_unique<ShaderProgram>("relief_shadow.vert", "relief_shadow_point.frag",
                                                            shader_directory)) {
  glBindVertexArray(vertex_array_.get());
  glBindBuffer(GL_ARRAY_BUFFER, vertices_.get());
  glBufferData(GL_ARRAY_BUFFER, 4 * sizeof(glm::vec3), nullptr, GL_DYNAMIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(glm::vec3), nullptr);
  glBindVertexArray(0);
  check_gl("creating the relief renderer");
}

ReliefRenderer::~ReliefRenderer() = default;

void ReliefRenderer::upload(const ReliefImages& images) {
  const glm::ivec2 size(images.height.width, images.height.height);
  if (images.height.empty()) throw InputError("relief maps", "the height map is empty");
  if (images.normal.width != size.x || images.normal.height != size.y || images.albedo.width != size.x ||
      images.albedo.height != size.y)
    throw InputError("relief maps", "height, normal and albedo maps differ in size");
  upload_texture(height_, images.height);
  // Every low-pass level the map has room for; a light size reads the first few (update_bounds).
  low_pass_levels_ = low_pass_pyramid(
      images.height, low_pass_level_count(size.x, size.y, std::numeric_limits<float>::infinity()));
  const std::vector<Image<float>> texture_levels = low_pass_texture_levels(low_pass_levels_);
  upload_texture_levels(low_pass_, texture_levels, true);
  low_pass_texels_ = glm::vec2(texture_levels.front().width, texture_levels.front().height);
  bound_levels_ = 0;
  upload_texture(normal_, images.normal);
  upload_texture(albedo_, images.albedo);  // decoded in the shader, by the CPU preview's formula
  allocate(&fine_, size);
  int factor = 1;
  while (std::max(size.x, size.y) > 256 * factor) factor *= 2;
  allocate(&coarse_, (size + factor - 1) / factor);
  last_key_ = ShadowKey();
  size_ = size;
  extent_ = {1.0f, float(size.y) / float(size.x)};
  top_ = *std::max_element(images.height.pixels.begin(), images.height.pixels.end());
  // The quad sits on the slab top; a hair above it so a flat canvas still has a slab to march through.
  const float z = top_ + 1e-6f;
  const glm::vec3 corners[4] = {{0, 0, z}, {extent_.x, 0, z}, {0, extent_.y, z}, {extent_.x, extent_.y, z}};
  glBindBuffer(GL_ARRAY_BUFFER, vertices_.get());
  glBufferSubData(GL_ARRAY_BUFFER, 0, sizeof corners, corners);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  check_gl("uploading the relief quad");
}

void ReliefRenderer::allocate(ShadowLayer* layer, glm::ivec2 size) {
  upload_texture(layer->texture, Image<float>(size.x, size.y, 1.0f));
  glBindFramebuffer(GL_FRAMEBUFFER, layer->framebuffer.get());
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, layer->texture.get(), 0);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (status != GL_FRAMEBUFFER_COMPLETE) throw GlError("the relief shadow framebuffer is incomplete");
  layer->size = size;
  layer->key = ShadowKey();
}

void ReliefRenderer::update_bounds(float light_size) {
  const int levels =
      std::min(low_pass_level_count(size_.x, size_.y, light_size), int(low_pass_levels_.size()));
  if (levels == bound_levels_) return;
  const std::vector<std::vector<Image<float>>> layers =
      height_pyramid(std::vector<Image<float>>(low_pass_levels_.begin(), low_pass_levels_.begin() + levels));
  upload_texture_layers(height_max_, layers);
  max_level_ = int(layers.front().size());  // they start at mip level 1
  bound_levels_ = levels;
}

void ReliefRenderer::bind_maps(const Texture& shadow) const {
  const GLuint textures[5] = {height_.get(), normal_.get(), albedo_.get(), shadow.get(), low_pass_.get()};
  for (int i = 0; i < 5; ++i) {
    glActiveTexture(GLenum(GL_TEXTURE0 + i));
    glBindTexture(GL_TEXTURE_2D, textures[i]);
  }
  glActiveTexture(GL_TEXTURE5);
  glBindTexture(GL_TEXTURE_2D_ARRAY, height_max_.get());
  glActiveTexture(GL_TEXTURE0);
}

ReliefRenderer::ShadowKey ReliefRenderer::shadow_key(const ReliefSettings& settings) {
  const float size = settings.light_size;
  return {settings.light, std::clamp(settings.shadow_max, 1, 256),
          std::isfinite(size) ? std::max(size, 0.0f) : 0.0f};
}

Image<float> ReliefRenderer::shadow_visibility(const ReliefSettings& settings, bool skip) {
  if (!ready()) throw GlError("no relief maps to shadow");
  render_shadows(&fine_, shadow_key(settings), skip);
  if (!skip) fine_.key = ShadowKey();  // drawn only as a reference
  Image<float> visibility(fine_.size.x, fine_.size.y);
  GLint framebuffer = 0;
  glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &framebuffer);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fine_.framebuffer.get());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  // Framebuffer row 0 is the maps' top row (the shadow pass's t = 0).
  glReadPixels(0, 0, fine_.size.x, fine_.size.y, GL_RED, GL_FLOAT, visibility.pixels.data());
  glBindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(framebuffer));
  check_gl("reading the relief shadows back");
  return visibility;
}

const ReliefRenderer::ShadowLayer& ReliefRenderer::update_shadows(const ReliefSettings& settings) {
  const ShadowKey key = shadow_key(settings);
  const bool moving = last_key_.shadow_max > 0 && key != last_key_;
  last_key_ = key;
  if (key == fine_.key) return fine_;
  // A light that moves gets the coarse grid; one that holds still (or the first frame) the full one.
  ShadowLayer& layer = moving && coarse_.size != fine_.size ? coarse_ : fine_;
  if (layer.key != key) render_shadows(&layer, key);
  return layer;
}

void ReliefRenderer::render_shadows(ShadowLayer* layer, const ShadowKey& key, bool skip) {
  update_bounds(key.light_size);
  if (timing_) glFinish();  // time this pass alone
  const Stopwatch clock;
  const double cpu_start = process_cpu_ms();
  GLint framebuffer = 0, viewport[4];
  glGetIntegerv(GL_FRAMEBUFFER_BINDING, &framebuffer);
  glGetIntegerv(GL_VIEWPORT, viewport);
  glBindFramebuffer(GL_FRAMEBUFFER, layer->framebuffer.get());
  glViewport(0, 0, layer->size.x, layer->size.y);
  // A point light reads the map alone: the program without low-pass lookups (formula 2).
  ShaderProgram& p = bound_levels_ > 1 ? *shadow_program_ : *point_shadow_program_;
  p.use();
  p.set("u_height", 0);
  p.set("u_normal", 1);
  p.set("u_extent", extent_);
  p.set("u_texels", glm::vec2(size_));
  p.set("u_top", top_ + 1e-6f);
  p.set("u_light", key.light);
  p.set("u_shadow_max", key.shadow_max);
  p.set("u_low_pass", 4);
  p.set("u_low_pass_texels", low_pass_texels_);
  p.set("u_levels", bound_levels_);
  p.set("u_light_size", key.light_size);
  p.set("u_height_max", 5);
  p.set("u_max_level", max_level_);
  p.set("u_skip", skip ? 1 : 0);
  bind_maps(layer->texture);
  // The layer being written must not also be bound for reading.
  glActiveTexture(GL_TEXTURE3);
  glBindTexture(GL_TEXTURE_2D, 0);
  glActiveTexture(GL_TEXTURE0);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  glBindVertexArray(empty_vertex_array_.get());
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
  glBindFramebuffer(GL_FRAMEBUFFER, GLuint(framebuffer));
  glViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
  layer->key = key;
  ++layer->passes;
  if (timing_) {
    glFinish();
    layer->times.add(clock.elapsed_ms(), process_cpu_ms() - cpu_start);
  }
}

void ReliefRenderer::draw(const OrbitCamera& camera, float aspect, const ReliefSettings& settings) {
  if (!ready()) return;
  const Texture& shadow = settings.self_shadowing ? update_shadows(settings).texture : fine_.texture;
  ShaderProgram& p = *program_;
  p.use();
  p.set("u_view_projection", camera.projection(aspect) * camera.view());
  p.set("u_extent", extent_);
  p.set("u_texels", glm::vec2(size_));
  p.set("u_top", top_ + 1e-6f);
  p.set("u_eye", camera.eye());
  const glm::mat4 inverse_view = glm::inverse(camera.view());
  p.set("u_view_direction", glm::normalize(glm::vec3(inverse_view * glm::vec4(0, 0, -1, 0))));
  p.set("u_orthographic", camera.orthographic ? 1 : 0);
  p.set("u_linear_min", std::max(settings.linear_min, 1));
  p.set("u_linear_max", std::clamp(settings.linear_max, std::max(settings.linear_min, 1), 256));
  p.set("u_binary_steps", std::clamp(settings.binary_steps, 0, 32));
  p.set("u_self_shadowing", settings.self_shadowing ? 1 : 0);
  p.set("u_light", settings.light);
  p.set(std::string("u_material"), settings.material);
  p.set("u_background", settings.background);
  p.set("u_height", 0);
  p.set("u_normal", 1);
  p.set("u_albedo", 2);
  p.set("u_shadow", 3);
  bind_maps(shadow);
  glDisable(GL_CULL_FACE);
  glDisable(GL_DEPTH_TEST);
  glBindVertexArray(vertex_array_.get());
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  glBindVertexArray(0);
}

OrbitCamera relief_camera(glm::vec2 extent, float aspect, float top) {
  OrbitCamera camera;
  camera.orthographic = true;
  camera.target = glm::vec3(extent * 0.5f, 0.0f);
  camera.ortho_half_height = std::max(extent.y * 0.5f, extent.x * 0.5f / std::max(aspect, 1e-6f));
  camera.distance = 2.0f * (std::max(extent.x, extent.y) + std::max(top, 0.0f));
  return camera;
}

glm::vec2 point_on_canvas(const OrbitCamera& camera, glm::vec2 pixel, glm::vec2 viewport, float plane_z) {
  const Ray ray = camera.ray(pixel, viewport);
  if (std::abs(ray.direction.z) < 1e-6f) return glm::vec2(camera.target);
  const float t = (plane_z - ray.origin.z) / ray.direction.z;
  return t > 0.0f ? glm::vec2(ray.origin + t * ray.direction) : glm::vec2(camera.target);
}

}  // namespace relievo::view
