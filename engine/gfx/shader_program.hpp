#pragma once
// A linked GLSL program owned by one context. Compile and link failures throw with the driver's
// log, named after the program, so a broken shader says where it broke.

#include <GL/glcorearb.h>

#include "engine/gfx/gl.hpp"

namespace sks::gfx {

class ShaderProgram {
 public:
  // `name` is for messages only. Needs the owning context current; so does the destructor.
  ShaderProgram(const gl::Api& api, const char* name, const char* vertex_source, const char* fragment_source);
  ~ShaderProgram();
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;

  GLuint id() const { return program_; }
  void use() const;
  // Throws std::runtime_error when the program has no active uniform of that name.
  GLint uniform(const char* uniform_name) const;
  // -1 (which glUniform* ignores) when the program has no such active uniform: for a uniform one
  // variant of a shader uses and another compiles away.
  GLint optional_uniform(const char* uniform_name) const;

 private:
  const gl::Api& api_;
  const char* name_;
  GLuint program_ = 0;
};

}  // namespace sks::gfx
