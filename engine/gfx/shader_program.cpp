#include "engine/gfx/shader_program.hpp"

#include <stdexcept>
#include <string>

namespace sks::gfx {

namespace {

std::string shader_log(const gl::Api& api, GLuint shader) {
  GLint length = 0;
  api.GetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<std::size_t>(length > 0 ? length : 1), '\0');
  api.GetShaderInfoLog(shader, static_cast<GLsizei>(log.size()), nullptr, log.data());
  return log.c_str();
}

std::string program_log(const gl::Api& api, GLuint program) {
  GLint length = 0;
  api.GetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<std::size_t>(length > 0 ? length : 1), '\0');
  api.GetProgramInfoLog(program, static_cast<GLsizei>(log.size()), nullptr, log.data());
  return log.c_str();
}

GLuint compile(const gl::Api& api, const char* program_name, GLenum stage, const char* source) {
  const GLuint shader = api.CreateShader(stage);
  const char* stage_name = stage == GL_VERTEX_SHADER ? "vertex" : "fragment";
  if (shader == 0)
    throw std::runtime_error(std::string("shader program '") + program_name + "': cannot create the " + stage_name +
                             " shader");
  api.ShaderSource(shader, 1, &source, nullptr);
  api.CompileShader(shader);
  GLint compiled = GL_FALSE;
  api.GetShaderiv(shader, GL_COMPILE_STATUS, &compiled);
  if (compiled != GL_TRUE) {
    const std::string log = shader_log(api, shader);
    api.DeleteShader(shader);
    throw std::runtime_error(std::string("shader program '") + program_name + "': the " + stage_name +
                             " shader does not compile:\n" + log);
  }
  return shader;
}

GLuint link(const gl::Api& api, const char* program_name, GLuint vertex, GLuint fragment) {
  const GLuint program = api.CreateProgram();
  api.AttachShader(program, vertex);
  api.AttachShader(program, fragment);
  api.LinkProgram(program);
  api.DetachShader(program, vertex);
  api.DetachShader(program, fragment);
  GLint linked = GL_FALSE;
  api.GetProgramiv(program, GL_LINK_STATUS, &linked);
  if (linked != GL_TRUE) {
    const std::string log = program_log(api, program);
    api.DeleteProgram(program);
    throw std::runtime_error(std::string("shader program '") + program_name + "' does not link:\n" + log);
  }
  return program;
}

}  // namespace

ShaderProgram::ShaderProgram(const gl::Api& api, const char* name, const char* vertex_source,
                             const char* fragment_source)
    : api_(api), name_(name) {
  const GLuint vertex = compile(api_, name_, GL_VERTEX_SHADER, vertex_source);
  GLuint fragment = 0;
  try {
    fragment = compile(api_, name_, GL_FRAGMENT_SHADER, fragment_source);
    program_ = link(api_, name_, vertex, fragment);
  } catch (...) {
    api_.DeleteShader(vertex);
    if (fragment != 0) api_.DeleteShader(fragment);
    throw;
  }
  api_.DeleteShader(vertex);
  api_.DeleteShader(fragment);
}

ShaderProgram::~ShaderProgram() { api_.DeleteProgram(program_); }

void ShaderProgram::use() const { api_.UseProgram(program_); }

GLint ShaderProgram::uniform(const char* uniform_name) const {
  const GLint location = api_.GetUniformLocation(program_, uniform_name);
  if (location < 0)
    throw std::runtime_error(std::string("shader program '") + name_ + "' has no active uniform '" + uniform_name + "'");
  return location;
}

GLint ShaderProgram::optional_uniform(const char* uniform_name) const { return api_.GetUniformLocation(program_, uniform_name); }

}  // namespace sks::gfx
