#define GL_GLEXT_PROTOTYPES
#include "gui/gl_program.h"

#include <GL/gl.h>
#include <GL/glext.h>

namespace cogform::gui {
namespace {

bool Compile(GLenum type, const char* source, GLuint* shader, std::string* error) {
  *shader = glCreateShader(type);
  glShaderSource(*shader, 1, &source, nullptr);
  glCompileShader(*shader);
  GLint ok = 0;
  glGetShaderiv(*shader, GL_COMPILE_STATUS, &ok);
  if (ok) return true;
  char log[1024];
  glGetShaderInfoLog(*shader, sizeof log, nullptr, log);
  *error = std::string("shader compile failed: ") + log;
  glDeleteShader(*shader);
  return false;
}

}  // namespace

unsigned LinkProgram(const char* vertex_source, const char* fragment_source, std::string* error) {
  GLuint vs, fs;
  if (!Compile(GL_VERTEX_SHADER, vertex_source, &vs, error)) return 0;
  if (!Compile(GL_FRAGMENT_SHADER, fragment_source, &fs, error)) {
    glDeleteShader(vs);
    return 0;
  }
  GLuint program = glCreateProgram();
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  glLinkProgram(program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (ok) return program;
  *error = "shader link failed";
  glDeleteProgram(program);
  return 0;
}

}  // namespace cogform::gui
