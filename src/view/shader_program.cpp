#include "view/shader_program.h"

#include <algorithm>
#include <glm/gtc/type_ptr.hpp>
#include <vector>

#include "core/error.h"
#include "view/shader_source.h"

namespace relievo::view {

namespace {

std::string shader_log(GLuint shader) {
  GLint length = 0;
  glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
  std::string log(size_t(std::max(length, 1)), '\0');
  glGetShaderInfoLog(shader, length, nullptr, log.data());
  return log.c_str();
}

std::string program_log(GLuint program) {
  GLint length = 0;
  glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
  std::string log(size_t(std::max(length, 1)), '\0');
  glGetProgramInfoLog(program, length, nullptr, log.data());
  return log.c_str();
}

/// One line: GlError messages are printed as a single line by the mains.
std::string one_line(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  for (char& c : text)
    if (c == '\n') c = ';';
  return text;
}

GLuint compile(GLenum stage, const std::string& name, const std::filesystem::path& directory) {
  const ShaderText source = load_shader(name, directory);
  const GLuint shader = glCreateShader(stage);
  if (shader == 0) throw GlError("shader " + name + ": glCreateShader failed");
  const char* text = source.text.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    const std::string log = name_log_locations(shader_log(shader), source);
    glDeleteShader(shader);
    throw GlError("shader " + name + " (" + source.origin + ") does not compile: " + one_line(log));
  }
  return shader;
}

}  // namespace

ShaderProgram::ShaderProgram(const std::string& vertex_name, const std::string& fragment_name,
                             const std::filesystem::path& directory) {
  const GLuint vertex = compile(GL_VERTEX_SHADER, vertex_name, directory);
  GLuint fragment = 0;
  try {
    fragment = compile(GL_FRAGMENT_SHADER, fragment_name, directory);
  } catch (...) {
    glDeleteShader(vertex);
    throw;
  }
  program_ = glCreateProgram();
  glAttachShader(program_, vertex);
  glAttachShader(program_, fragment);
  glLinkProgram(program_);
  glDeleteShader(vertex);
  glDeleteShader(fragment);
  GLint ok = GL_FALSE;
  glGetProgramiv(program_, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    const std::string log = program_log(program_);
    glDeleteProgram(program_);
    throw GlError("program " + vertex_name + " + " + fragment_name + " does not link: " + one_line(log));
  }
}

ShaderProgram::~ShaderProgram() {
  if (program_ != 0) glDeleteProgram(program_);
}

GLint ShaderProgram::location(const char* name) {
  const auto found = locations_.find(name);
  if (found != locations_.end()) return found->second;
  const GLint loc = glGetUniformLocation(program_, name);
  locations_.emplace(name, loc);
  return loc;
}

void ShaderProgram::set(const char* name, int value) {
  glUniform1i(location(name), value);
}
void ShaderProgram::set(const char* name, float value) {
  glUniform1f(location(name), value);
}
void ShaderProgram::set(const char* name, glm::vec2 value) {
  glUniform2fv(location(name), 1, glm::value_ptr(value));
}
void ShaderProgram::set(const char* name, glm::vec3 value) {
  glUniform3fv(location(name), 1, glm::value_ptr(value));
}
void ShaderProgram::set(const char* name, glm::vec4 value) {
  glUniform4fv(location(name), 1, glm::value_ptr(value));
}
void ShaderProgram::set(const char* name, const glm::mat3& value) {
  glUniformMatrix3fv(location(name), 1, GL_FALSE, glm::value_ptr(value));
}
void ShaderProgram::set(const char* name, const glm::mat4& value) {
  glUniformMatrix4fv(location(name), 1, GL_FALSE, glm::value_ptr(value));
}

void ShaderProgram::set(const std::string& name, const Material& material) {
  set((name + ".ambient").c_str(), material.ambient);
  set((name + ".diffuse").c_str(), material.diffuse);
  set((name + ".specular").c_str(), material.specular);
  set((name + ".shininess").c_str(), material.shininess);
  set((name + ".metallic").c_str(), material.metallic);
}

}  // namespace relievo::view
