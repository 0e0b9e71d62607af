#pragma once
// Typed glProgramUniform* setters for one program, by uniform name, converting doubles to floats.
// A name the program lacks is location -1, which GL ignores: with gl::uniformChecks() (debug
// builds, the tests) a name no shader of the program declares throws instead, so a misspelt or
// removed uniform cannot silently leave its value unset.
#include "gl/GLObjects.h"
#include "gl/ShaderLibrary.h"

#include <glm/glm.hpp>

#include <vector>

#include "halo/Halo.h"

namespace halo::pipeline {

struct Uniforms {
    GLuint prog;
    GLint loc(const char* n) const {
        const GLint l = glGetUniformLocation(prog, n);
        if (l < 0 && gl::uniformChecks()) gl::checkUniformDeclared(prog, n);
        return l;
    }
    void i(const char* n, int v) const { glProgramUniform1i(prog, loc(n), v); }
    void i2(const char* n, glm::ivec2 v) const { glProgramUniform2i(prog, loc(n), v.x, v.y); }
    void f(const char* n, double v) const { glProgramUniform1f(prog, loc(n), float(v)); }
    void v2(const char* n, glm::dvec2 v) const { glProgramUniform2f(prog, loc(n), float(v.x), float(v.y)); }
    void v3(const char* n, glm::dvec3 v) const {
        glProgramUniform3f(prog, loc(n), float(v.x), float(v.y), float(v.z));
    }
    void v4(const char* n, glm::dvec4 v) const {
        glProgramUniform4f(prog, loc(n), float(v.x), float(v.y), float(v.z), float(v.w));
    }
    /// A vec4 array (one entry a halo group, say).
    void v4s(const char* n, const std::vector<glm::vec4>& v) const {
        if (!v.empty()) glProgramUniform4fv(prog, loc(n), GLsizei(v.size()), &v[0][0]);
    }
    /// An ivec4 array.
    void iv4s(const char* n, const std::vector<glm::ivec4>& v) const {
        if (!v.empty()) glProgramUniform4iv(prog, loc(n), GLsizei(v.size()), &v[0][0]);
    }
    void m3(const char* n, const glm::dmat3& m) const {
        const glm::mat3 fm(m);
        glProgramUniformMatrix3fv(prog, loc(n), 1, GL_FALSE, &fm[0][0]);
    }
    void m4(const char* n, const glm::dmat4& m) const {
        const glm::mat4 fm(m);
        glProgramUniformMatrix4fv(prog, loc(n), 1, GL_FALSE, &fm[0][0]);
    }
};

/// Per-channel values as one vec4 a group of four channels, for the first `groups` groups.
inline std::vector<glm::vec4> perGroup(const HaloValues& v, int groups) {
    std::vector<glm::vec4> out(std::size_t(groups), glm::vec4(0));
    for (int g = 0; g < groups; ++g)
        for (int c = 0; c < kHaloGroupSize; ++c) out[std::size_t(g)][c] = float(v[std::size_t(g * kHaloGroupSize + c)]);
    return out;
}

} // namespace halo::pipeline
