// gl-osmesa: Mesa's off-screen GL (llvmpipe) without any window system. The context is made current on a tiny
// private color buffer only because OSMesa requires one; every Facet render pass draws into an FBO.
#include <GL/osmesa.h>

#include <string>
#include <vector>

#include "GlContext.h"

namespace facet::rhi::gl {

namespace {

constexpr int kBufferSize = 4;  // the private default framebuffer: 4x4 RGBA8, never drawn to

GlProc osmesaLoader(const char* name) { return reinterpret_cast<GlProc>(OSMesaGetProcAddress(name)); }

class OsMesaContext final : public GlContext {
public:
    explicit OsMesaContext(OSMesaContext context)
        : m_context(context), m_buffer(size_t(kBufferSize) * kBufferSize * 4) {}
    ~OsMesaContext() override {
        if (OSMesaGetCurrentContext() == m_context) releaseCurrent();
        OSMesaDestroyContext(m_context);
    }
    const char* platformName() const override { return "gl-osmesa"; }
    GlGetProcAddress procAddressLoader() const override { return &osmesaLoader; }
    bool madeCurrent() const { return OSMesaGetCurrentContext() == m_context; }

protected:
    void makeCurrentImpl() override {
        OSMesaMakeCurrent(m_context, m_buffer.data(), GL_UNSIGNED_BYTE, kBufferSize, kBufferSize);
    }
    // OSMesa documents (nullptr, nullptr, 0, 0, 0) as "release the current context".
    void releaseCurrent() override { OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0); }
    bool isStillCurrent() const override { return OSMesaGetCurrentContext() == m_context; }

private:
    OSMesaContext m_context;
    std::vector<unsigned char> m_buffer;
};

}  // namespace

Result<std::unique_ptr<GlContext>> createOsMesaContext(bool debug) {
    // OSMesa has no debug-context attribute; debug output is enabled on the context itself by the device
    // (glEnable(GL_DEBUG_OUTPUT)), which Mesa honours in any context.
    (void)debug;
    const int attribs[] = {OSMESA_FORMAT,
                           OSMESA_RGBA,
                           OSMESA_DEPTH_BITS,
                           0,
                           OSMESA_STENCIL_BITS,
                           0,
                           OSMESA_ACCUM_BITS,
                           0,
                           OSMESA_PROFILE,
                           OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION,
                           4,
                           OSMESA_CONTEXT_MINOR_VERSION,
                           5,
                           0};
    OSMesaContext context = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!context) return makeError("gl-osmesa: OSMesaCreateContextAttribs(OSMESA_CORE_PROFILE, 4.5) failed");
    auto result = std::make_unique<OsMesaContext>(context);
    result->makeCurrent();
    if (!result->madeCurrent()) return makeError("gl-osmesa: OSMesaMakeCurrent failed");
    return std::unique_ptr<GlContext>(std::move(result));
}

}  // namespace facet::rhi::gl
