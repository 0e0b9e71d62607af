#include "gl/ShaderLibrary.h"

#include "halo/Error.h"
#include "halo/GlBindings.h"

#include <cstdlib>
#include <cstring>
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
    // A comment may follow, saying what the file supplies.
    static const std::regex inc(R"(^\s*#include\s+\"([^\"]+)\"\s*(//.*)?$)");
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

std::string infoLog(GLuint sh) {
    GLint len = 0;
    glGetShaderiv(sh, GL_INFO_LOG_LENGTH, &len);
    std::string log(std::size_t(std::max(len, 1)), '\0');
    glGetShaderInfoLog(sh, std::max(len, 1), nullptr, log.data());
    log.resize(std::strlen(log.c_str()));
    return log;
}

// Compiles one stage; its info log (warnings) is appended to `log`.
GLuint compile(GLenum type, const std::string& file, const std::vector<std::string>& defines, std::string& log) {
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
    const std::string shaderLog = infoLog(sh);
    if (!ok) {
        glDeleteShader(sh);
        throw RenderError("cannot compile shader " + file + ":\n" + mapLog(shaderLog, files));
    }
    if (!shaderLog.empty()) log += file + ":\n" + mapLog(shaderLog, files);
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
    if (auto it = cache_.find(key); it != cache_.end()) {
        use_.splice(use_.begin(), use_, it->second.use);
        return it->second.program.id();
    }
    std::string log;
    // No vertex file: `fragmentFile` is a compute shader (compute()).
    const GLuint vs = vertexFile.empty() ? 0 : compile(GL_VERTEX_SHADER, vertexFile, defines, log);
    GLuint fs = 0;
    try {
        fs = compile(vs ? GL_FRAGMENT_SHADER : GL_COMPUTE_SHADER, fragmentFile, defines, log);
    } catch (...) {
        if (vs) glDeleteShader(vs);
        throw;
    }
    Program p(glCreateProgram());
    const std::string label = vs ? vertexFile + " + " + fragmentFile : fragmentFile;  // for messages and GL debuggers
    glObjectLabel(GL_PROGRAM, p.id(), GLsizei(label.size()), label.c_str());
    if (vs) glAttachShader(p.id(), vs);
    glAttachShader(p.id(), fs);
    glLinkProgram(p.id());
    // Deleted while attached, the shaders live on with the program: Uniforms reads their source
    // to tell a misspelt uniform from one the compiler dropped.
    if (vs) glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = 0;
    glGetProgramiv(p.id(), GL_LINK_STATUS, &ok);
    GLint len = 0;
    glGetProgramiv(p.id(), GL_INFO_LOG_LENGTH, &len);
    std::string linkLog(std::size_t(std::max(len, 1)), '\0');
    glGetProgramInfoLog(p.id(), std::max(len, 1), nullptr, linkLog.data());
    linkLog.resize(std::strlen(linkLog.c_str()));
    if (!ok) throw RenderError("cannot link " + label + ":\n" + linkLog);
    if (!linkLog.empty()) log += "link " + label + ":\n" + linkLog;
    lastLog_ = log;
    ++compiled_;
    const GLuint id = p.id();
    if (cache_.size() >= kCacheBound) {  // the least recently used goes
        cache_.erase(use_.back());
        use_.pop_back();
    }
    use_.push_front(key);
    cache_.emplace(key, Entry{std::move(p), use_.begin()});
    return id;
}

namespace {
bool& checksFlag() {
#ifdef NDEBUG
    static bool on = [] {
        const char* e = std::getenv("HALO_CHECK_UNIFORMS");
        return e && std::string(e) == "1";
    }();
#else
    static bool on = true;
#endif
    return on;
}
} // namespace

bool uniformChecks() { return checksFlag(); }
void setUniformChecks(bool on) { checksFlag() = on; }

void checkUniformDeclared(GLuint prog, const char* name) {
    GLuint shaders[4] = {};
    GLsizei n = 0;
    glGetAttachedShaders(prog, 4, &n, shaders);
    // "uniform <type> name" followed by an array size, an initialiser or the end of the
    // declaration; layout qualifiers come before "uniform".
    const std::regex decl("\\buniform\\s+\\w+\\s+" + std::string(name) + "\\s*[\\[;=]");
    for (GLsizei i = 0; i < n; ++i) {
        GLint len = 0;
        glGetShaderiv(shaders[i], GL_SHADER_SOURCE_LENGTH, &len);
        std::string src(std::size_t(std::max(len, 1)), '\0');
        glGetShaderSource(shaders[i], std::max(len, 1), nullptr, src.data());
        if (std::regex_search(src, decl)) return;
    }
    char label[256] = {};
    glGetObjectLabel(GL_PROGRAM, prog, GLsizei(sizeof label), nullptr, label);
    throw RenderError("uniform " + std::string(name) + " is set, but program " + std::to_string(prog) + " (" + label +
                      ") declares no uniform of that name: misspelt, or gone from the shaders");
}

} // namespace halo::gl

