#include "context/Contexts.h"

#include "halo/Error.h"

namespace halo {

namespace detail {
std::string glDescription(const ProcLoader& loader) {
    using GetString = const unsigned char* (*)(unsigned int);
    auto getString = reinterpret_cast<GetString>(loader("glGetString"));
    if (!getString) return "(no glGetString)";
    const auto* r = getString(0x1F01);  // GL_RENDERER
    const auto* v = getString(0x1F02);  // GL_VERSION
    return std::string(r ? reinterpret_cast<const char*>(r) : "?") + ", OpenGL " +
           (v ? reinterpret_cast<const char*>(v) : "?");
}
#ifndef HALO_WITH_EGL
std::unique_ptr<GLContext> createEGL() {
    throw ContextError("this build of Halo Studio has no EGL support (rebuild with HALO_WITH_EGL)");
}
#endif
} // namespace detail

std::unique_ptr<GLContext> createHeadlessContext(ContextKind kind) {
    return kind == ContextKind::EGL ? detail::createEGL() : detail::createOSMesa();
}

bool parseContextKind(const std::string& name, ContextKind& out) {
    if (name == "osmesa") { out = ContextKind::OSMesa; return true; }
    if (name == "egl") { out = ContextKind::EGL; return true; }
    return false;
}

bool eglAvailable() {
#ifdef HALO_WITH_EGL
    return true;
#else
    return false;
#endif
}

} // namespace halo
