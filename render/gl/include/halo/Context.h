#pragma once
// Where a GL 4.5 core context comes from. The renderer only needs a current context and a way
// to look up GL entry points; OSMesa (CPU, the default headless), EGL without a display (GPU
// machines), and an external context (Qt's) all provide that.
#include <functional>
#include <memory>
#include <string>

namespace halo {

using GLProc = void (*)();
/// Looks up a GL entry point by name in the current context.
using ProcLoader = std::function<GLProc(const char*)>;

class GLContext {
public:
    virtual ~GLContext() = default;
    /// Makes the context current on the calling thread. Throws ContextError.
    virtual void makeCurrent() = 0;
    virtual ProcLoader loader() const = 0;
    /// "OSMesa llvmpipe (LLVM 15.0.6, 256 bits), OpenGL 4.5 (Core Profile) Mesa 22.3.6" etc.
    virtual std::string description() const = 0;
};

enum class ContextKind { OSMesa, EGL };

/// Makes and makes current a headless OpenGL 4.5 core context. Throws ContextError with the
/// reason when it cannot be made (library missing, version too low, no device).
std::unique_ptr<GLContext> createHeadlessContext(ContextKind kind);
/// "osmesa" or "egl"; false when unknown.
bool parseContextKind(const std::string& name, ContextKind& out);
/// True when this build includes the EGL context.
bool eglAvailable();

} // namespace halo
