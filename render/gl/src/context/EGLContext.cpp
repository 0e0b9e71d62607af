#include "context/Contexts.h"

#include "halo/Error.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstring>
#include <string>
#include <vector>

namespace halo::detail {

namespace {

std::string eglErr() {
    char buf[16];
    std::snprintf(buf, sizeof buf, "0x%04x", eglGetError());
    return buf;
}

bool hasExt(const char* list, const char* ext) {
    if (!list) return false;
    const std::size_t n = std::strlen(ext);
    for (const char* p = list; (p = std::strstr(p, ext)); p += n)
        if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
    return false;
}

class EGLContextImpl final : public GLContext {
public:
    EGLContextImpl() {
        const char* clientExt = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
        auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
            eglGetProcAddress("eglGetPlatformDisplayEXT"));
        // A GPU first (EGL_EXT_platform_device, as NVIDIA's driver offers), then Mesa's
        // surfaceless platform (llvmpipe or a DRI device), then the default display.
        if (getPlatformDisplay && hasExt(clientExt, "EGL_EXT_platform_device")) {
            auto queryDevices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
            EGLDeviceEXT devices[16];
            EGLint count = 0;
            if (queryDevices && queryDevices(16, devices, &count))
                for (EGLint i = 0; i < count && dpy_ == EGL_NO_DISPLAY; ++i) {
                    EGLDisplay d = getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
                    if (tryInit(d)) dpy_ = d;
                }
        }
        if (dpy_ == EGL_NO_DISPLAY && getPlatformDisplay && hasExt(clientExt, "EGL_MESA_platform_surfaceless")) {
            EGLDisplay d = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
            if (tryInit(d)) dpy_ = d;
        }
        if (dpy_ == EGL_NO_DISPLAY) {
            EGLDisplay d = eglGetDisplay(EGL_DEFAULT_DISPLAY);
            if (tryInit(d)) dpy_ = d;
        }
        if (dpy_ == EGL_NO_DISPLAY) throw ContextError("EGL: no display could be initialised (" + eglErr() + ")");
        if (!eglBindAPI(EGL_OPENGL_API)) throw ContextError("EGL: desktop OpenGL is not supported (" + eglErr() + ")");
        const EGLint cfgAttr[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
        EGLConfig cfg = nullptr;
        EGLint n = 0;
        const bool noConfig = hasExt(eglQueryString(dpy_, EGL_EXTENSIONS), "EGL_KHR_no_config_context");
        if (!eglChooseConfig(dpy_, cfgAttr, &cfg, 1, &n) || n < 1) {
            if (!noConfig) throw ContextError("EGL: no OpenGL config (" + eglErr() + ")");
            cfg = nullptr;
        }
        const EGLint ctxAttr[] = {EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 5,
                                  EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                  EGL_NONE};
        ctx_ = eglCreateContext(dpy_, cfg, EGL_NO_CONTEXT, ctxAttr);
        if (ctx_ == EGL_NO_CONTEXT)
            throw ContextError("EGL: cannot create an OpenGL 4.5 core context (" + eglErr() + ")");
        makeCurrent();
    }
    ~EGLContextImpl() override {
        if (dpy_ != EGL_NO_DISPLAY) {
            eglMakeCurrent(dpy_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
            if (ctx_ != EGL_NO_CONTEXT) eglDestroyContext(dpy_, ctx_);
            eglTerminate(dpy_);
        }
    }
    void makeCurrent() override {
        if (!eglMakeCurrent(dpy_, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx_))
            throw ContextError("EGL: cannot make the context current without a surface (" + eglErr() + ")");
    }
    ProcLoader loader() const override {
        return [](const char* name) { return reinterpret_cast<GLProc>(eglGetProcAddress(name)); };
    }
    std::string description() const override { return "EGL " + glDescription(loader()); }

private:
    static bool tryInit(EGLDisplay d) {
        if (d == EGL_NO_DISPLAY) return false;
        EGLint major = 0, minor = 0;
        return eglInitialize(d, &major, &minor) == EGL_TRUE;
    }
    EGLDisplay dpy_ = EGL_NO_DISPLAY;
    EGLContext ctx_ = EGL_NO_CONTEXT;
};

} // namespace

std::unique_ptr<GLContext> createEGL() { return std::make_unique<EGLContextImpl>(); }

} // namespace halo::detail
