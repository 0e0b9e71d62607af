#pragma once
// Builds programs from the embedded shader files: resolves #include "file", prepends #version
// the pipeline's constants (PipelineConstants.h, GlBindings.h) and the feature #defines, caches
// by (files, defines), and maps compile errors to file:line.
#include <cstddef>
#include <list>
#include <string>
#include <unordered_map>
#include <vector>

#include "gl/GLObjects.h"

namespace halo::gl {

class ShaderLibrary {
public:
    /// The most programs the cache keeps; the least recently used goes first. A frame asks for
    /// at most about ten (the slab, up to four update variants, the merge, the gradient, the
    /// spread, the final pass); the studio warms those of the frames one edit and one template
    /// away at the preview's size and the view's (halo/WarmPrograms.h): 62 for the CT head's
    /// dark-depth-halo scene (halo-bench edit). 128 keeps those and an export's and the next
    /// scene's, while a session that walks through many define combinations (the slab alone
    /// has millions) keeps at most 128 programs' compiled code, about 2 MB each on llvmpipe
    /// (the process's peak memory with 34 programs more: 69 MB more). A program id stays valid
    /// while fewer than kCacheBound other programs are asked for: the ids a frame holds are
    /// asked for in its own begin, about ten lookups before its last draw.
    static constexpr std::size_t kCacheBound = 128;

    /// Returns a linked program, compiling on first use. Throws RenderError with the file and
    /// line of a compile error.
    GLuint program(const std::string& vertexFile, const std::string& fragmentFile,
                   const std::vector<std::string>& defines = {});
    /// A compute program from `file` (cached with the others).
    GLuint compute(const std::string& file, const std::vector<std::string>& defines = {}) {
        return program("", file, defines);
    }
    std::size_t cachedPrograms() const { return cache_.size(); }
    /// Programs compiled (cache misses) since the library was made.
    int compiledPrograms() const { return compiled_; }
    /// The compile and link info logs of the last program compiled, file:line mapped; empty
    /// where the compiler had nothing to say (its warnings otherwise).
    const std::string& lastLog() const { return lastLog_; }

    /// The source text of an embedded file with #includes resolved; for tests and messages.
    static std::string source(const std::string& file);

private:
    struct Entry {
        Program program;
        std::list<std::string>::iterator use;  // its place in use_
    };
    std::unordered_map<std::string, Entry> cache_;
    std::list<std::string> use_;  // the keys, most recently used first
    int compiled_ = 0;
    std::string lastLog_;
};

/// Whether a uniform set by a name its program does not declare is an error (pipeline/
/// Uniforms.h): on in debug builds and where the environment sets HALO_CHECK_UNIFORMS=1 (the
/// tests do); off otherwise, where such a set stays the no-op GL makes of location -1.
bool uniformChecks();
void setUniformChecks(bool on);
/// For a uniform whose location is -1 in prog: throws RenderError naming the uniform and the
/// program's shader files when none of their sources declares it (misspelt, or gone from the
/// shaders); returns where one does (its feature's #if is off, or the compiler dropped it unused).
void checkUniformDeclared(GLuint prog, const char* name);

} // namespace halo::gl
