// ShaderProgram: a linked GLSL program built from a vertex and a fragment shader file, with uniform setters.
// Compile and link failures throw GlError carrying the driver's log, with file names in its locations.
#pragma once

#include <filesystem>
#include <glm/glm.hpp>
#include <string>
#include <unordered_map>

#include "render/shading.h"
#include "view/gl.h"

namespace relievo::view {

class ShaderProgram {
 public:
  /// Builds the program from `vertex_name` and `fragment_name` (e.g. "relief.vert", "relief.frag") found in
  /// `directory` (empty = the embedded copies; see shader_source.h).
  /// @throws GlError with the compile or link log.
  ShaderProgram(const std::string& vertex_name, const std::string& fragment_name,
                const std::filesystem::path& directory);
  ~ShaderProgram();
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;

  void use() const { glUseProgram(program_); }
  GLuint id() const { return program_; }

  /// Uniform setters; the program must be in use. Names the linker dropped (unused) are ignored.
  void set(const char* name, int value);
  void set(const char* name, float value);
  void set(const char* name, glm::vec2 value);
  void set(const char* name, glm::vec3 value);
  void set(const char* name, glm::vec4 value);
  void set(const char* name, const glm::mat3& value);
  void set(const char* name, const glm::mat4& value);
  /// A `Material` struct uniform (shaders/lighting.glsl): name.ambient, name.diffuse, ...
  void set(const std::string& name, const Material& material);

 private:
  GLint location(const char* name);
  GLuint program_ = 0;
  std::unordered_map<std::string, GLint> locations_;
};

}  // namespace relievo::view
