#pragma once
// Builds programs from the embedded shader files: resolves #include "file", prepends #version
// the pipeline's constants (PipelineConstants.h, GlBindings.h) and the feature #defines, caches
// by (files, defines), and maps compile errors to file:line.
#include <map>
#include <string>
#include <vector>

#include "gl/GLObjects.h"

namespace halo::gl {

class ShaderLibrary {
public:
    /// Returns a linked program, compiling on first use. Throws RenderError with the file and
    /// line of a compile error.
    GLuint program(const std::string& vertexFile, const std::string& fragmentFile,
                   const std::vector<std::string>& defines = {});
    std::size_t cachedPrograms() const { return cache_.size(); }

    /// The source text of an embedded file with #includes resolved; for tests and messages.
    static std::string source(const std::string& file);

private:
    std::map<std::string, Program> cache_;
};

} // namespace halo::gl
