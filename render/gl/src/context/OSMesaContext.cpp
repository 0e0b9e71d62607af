#include "context/Contexts.h"

#include "halo/Error.h"

#include <GL/osmesa.h>

#include <vector>

namespace halo::detail {

namespace {

class OSMesaContextImpl final : public GLContext {
public:
    OSMesaContextImpl() {
        const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0,
                               OSMESA_STENCIL_BITS, 0, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                               OSMESA_CONTEXT_MAJOR_VERSION, 4, OSMESA_CONTEXT_MINOR_VERSION, 5, 0};
        ctx_ = OSMesaCreateContextAttribs(attribs, nullptr);
        if (!ctx_)
            throw ContextError("cannot create an OSMesa OpenGL 4.5 core context (is Mesa's "
                               "libosmesa6 installed and recent enough?)");
        buffer_.assign(4, 0);
        makeCurrent();
    }
    ~OSMesaContextImpl() override {
        if (ctx_) OSMesaDestroyContext(ctx_);
    }
    void makeCurrent() override {
        if (!OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, 1, 1))
            throw ContextError("cannot make the OSMesa context current");
    }
    ProcLoader loader() const override {
        return [](const char* name) { return reinterpret_cast<GLProc>(OSMesaGetProcAddress(name)); };
    }
    std::string description() const override { return "OSMesa " + glDescription(loader()); }

private:
    OSMesaContext ctx_ = nullptr;
    std::vector<unsigned char> buffer_;
};

} // namespace

std::unique_ptr<GLContext> createOSMesa() { return std::make_unique<OSMesaContextImpl>(); }

} // namespace halo::detail
