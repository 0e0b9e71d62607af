#include "gl/ShaderLibrary.h"

#include "halo/Error.h"
#include "halo/GlBindings.h"

#include <regex>
#include <sstream>

namespace halo::detail {
const std::map<std::string, std::string>& embeddedShaders();
}

namespace halo::gl {

namespace {

// Expands includes; every line is tagged with a #line directive so errors name the file.
// GLSL's #line takes a source-string number, so files are numbered and the map kept.
std::string expand(const std::string& file, std::vector<std::string>& files, int depth) {
    if (depth > 8) throw RenderError("shader include depth exceeded at " + file);
    const auto& all = detail::embeddedShaders();
    const auto it = all.find(file);
    if (it == all.end()) throw RenderError("no embedded shader named " + file);
    const int id = int(files.size());
    files.push_back(file);
    std::istringstream in(it->second);
    std::ostringstream out;
    static const std::regex inc(R"(^\s*#include\s+\"([^\"]+)\"\s*$)");
    std::string line;
    int n = 0;
    out << "#line 1 " << id << "\n";
    while (std::getline(in, line)) {
        ++n;
        std::smatch m;
        if (std::regex_match(line, m, inc)) {
            out << expand(m[1].str(), files, depth + 1);
            out << "#line " << (n + 1) << " " << id << "\n";
        } else {
            out << line << "\n";
        }
    }
    return out.str();
}

std::string mapLog(const std::string& log, const std::vector<std::string>& files) {
    // Mesa and NVIDIA print "0:12(3): error" / "0(12) : error"; replace the leading number.
    std::ostringstream out;
    std::istringstream in(log);
    std::string line;
    static const std::regex mesa(R"(^(\d+):(\d+)\((\d+)\)(.*)$)");
    static const std::regex nv(R"(^(\d+)\((\d+)\)(.*)$)");
    while (std::getline(in, line)) {
        std::smatch m;
        if (std::regex_match(line, m, mesa) && std::stoul(m[1]) < files.size())
            out << files[std::stoul(m[1])] << ":" << m[2] << ":" << m[3] << m[4] << "\n";
        else if (std::regex_match(line, m, nv) && std::stoul(m[1]) < files.size())
            out << files[std::stoul(m[1])] << ":" << m[2] << m[3] << "\n";
        else
            out << line << "\n";
    }
    return out.str();
}

GLuint compile(GLenum type, const std::string& file, const std::vector<std::string>& defines) {
    std::vector<std::string> files;
    // The pipeline's constants (PipelineConstants.h, GlBindings.h), then the program's feature defines.
    static const std::vector<std::string> constants = shaderConstantDefines();
    std::string header = "#version 450 core\n";
    for (const auto& d : constants) header += "#define " + d + "\n";
    for (const auto& d : defines) header += "#define " + d + "\n";
    const std::string body = expand(file, files, 0);
    const std::string text = header + body;
    const GLuint sh = glCreateShader(type);
    const char* src = text.c_str();
    glShaderSource(sh, 1, &src, nullptr);
    glCompileShader(sh);
    GLint ok = 0;
    glGetShaderiv(sh, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        GLint len = 0;
        glGetShaderiv(sh, GL_INFO_LOG_LENGTH, &len);
        std::string log(std::size_t(std::max(len, 1)), '\0');
        glGetShaderInfoLog(sh, len, nullptr, log.data());
        glDeleteShader(sh);
        throw RenderError("cannot compile shader " + file + ":\n" + mapLog(log, files));
    }
    return sh;
}

} // namespace

std::string ShaderLibrary::source(const std::string& file) {
    std::vector<std::string> files;
    return expand(file, files, 0);
}

GLuint ShaderLibrary::program(const std::string& vertexFile, const std::string& fragmentFile,
                              const std::vector<std::string>& defines) {
    std::string key = vertexFile + "|" + fragmentFile;
    for (const auto& d : defines) key += "|" + d;
    if (auto it = cache_.find(key); it != cache_.end()) return it->second.id();
    const GLuint vs = compile(GL_VERTEX_SHADER, vertexFile, defines);
    GLuint fs = 0;
    try {
        fs = compile(GL_FRAGMENT_SHADER, fragmentFile, defines);
    } catch (...) {
        glDeleteShader(vs);
        throw;
    }
    Program p(glCreateProgram());
    glAttachShader(p.id(), vs);
    glAttachShader(p.id(), fs);
    glLinkProgram(p.id());
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = 0;
    glGetProgramiv(p.id(), GL_LINK_STATUS, &ok);
    if (!ok) {
        GLint len = 0;
        glGetProgramiv(p.id(), GL_INFO_LOG_LENGTH, &len);
        std::string log(std::size_t(std::max(len, 1)), '\0');
        glGetProgramInfoLog(p.id(), len, nullptr, log.data());
        throw RenderError("cannot link " + vertexFile + " + " + fragmentFile + ":\n" + log);
    }
    const GLuint id = p.id();
    cache_.emplace(key, std::move(p));
    return id;
}

} // namespace halo::gl
