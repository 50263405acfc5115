// SPDX-License-Identifier: MIT
#include "lumigraph/render/gl/gl_program.h"

#include "lumigraph/core/error.h"

#include <epoxy/gl.h>

namespace lumigraph {
namespace {

GLuint compile(GLenum type, const char* source, std::string_view what) {
    const GLuint s = glCreateShader(type);
    glShaderSource(s, 1, &source, nullptr);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[4096] = {};
        glGetShaderInfoLog(s, sizeof log, nullptr, log);
        glDeleteShader(s);
        fail("{}: shader does not compile: {}", what, log);
    }
    return s;
}

} // namespace

unsigned link_gl_program(const char* vertex_source, const char* fragment_source, std::string_view what) {
    const GLuint vs = compile(GL_VERTEX_SHADER, vertex_source, what);
    const GLuint fs = compile(GL_FRAGMENT_SHADER, fragment_source, what);
    const GLuint p = glCreateProgram();
    glAttachShader(p, vs);
    glAttachShader(p, fs);
    glLinkProgram(p);
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = 0;
    glGetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) {
        char log[4096] = {};
        glGetProgramInfoLog(p, sizeof log, nullptr, log);
        glDeleteProgram(p);
        fail("{}: program does not link: {}", what, log);
    }
    return p;
}

} // namespace lumigraph
