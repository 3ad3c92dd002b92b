// gl-egl: a headless desktop-GL context on Mesa's surfaceless EGL platform. All rendering goes to FBOs.
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstring>
#include <string>

#include "GlContext.h"

namespace facet::rhi::gl {

namespace {

// The surfaceless display is one per process and shared by every gl-egl device; eglTerminate would destroy
// the other devices' contexts, so it is terminated only when the last device using it goes away.
int g_displayUsers = 0;

std::string eglErrorName(EGLint error) {
    switch (error) {
        case EGL_SUCCESS:
            return "EGL_SUCCESS";
        case EGL_NOT_INITIALIZED:
            return "EGL_NOT_INITIALIZED";
        case EGL_BAD_ACCESS:
            return "EGL_BAD_ACCESS";
        case EGL_BAD_ALLOC:
            return "EGL_BAD_ALLOC";
        case EGL_BAD_ATTRIBUTE:
            return "EGL_BAD_ATTRIBUTE";
        case EGL_BAD_CONFIG:
            return "EGL_BAD_CONFIG";
        case EGL_BAD_CONTEXT:
            return "EGL_BAD_CONTEXT";
        case EGL_BAD_DISPLAY:
            return "EGL_BAD_DISPLAY";
        case EGL_BAD_MATCH:
            return "EGL_BAD_MATCH";
        case EGL_BAD_PARAMETER:
            return "EGL_BAD_PARAMETER";
        case EGL_BAD_SURFACE:
            return "EGL_BAD_SURFACE";
        default:
            return "EGL error " + std::to_string(error);
    }
}

std::string failure(const char* call) {
    return std::string("gl-egl: ") + call + " failed (" + eglErrorName(eglGetError()) + ")";
}

bool hasExtension(const char* list, const char* name) {
    if (!list) return false;
    size_t length = std::strlen(name);
    for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += length)
        if ((p == list || p[-1] == ' ') && (p[length] == ' ' || p[length] == '\0')) return true;
    return false;
}

GlProc eglLoader(const char* name) { return reinterpret_cast<GlProc>(eglGetProcAddress(name)); }

class EglContext final : public GlContext {
public:
    EglContext(EGLDisplay display, EGLContext context) : m_display(display), m_context(context) {}
    ~EglContext() override {
        if (eglGetCurrentContext() == m_context)
            eglMakeCurrent(m_display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglDestroyContext(m_display, m_context);
        if (--g_displayUsers == 0) eglTerminate(m_display);
    }
    const char* platformName() const override { return "gl-egl"; }
    GlGetProcAddress procAddressLoader() const override { return &eglLoader; }

protected:
    void makeCurrentImpl() override { eglMakeCurrent(m_display, EGL_NO_SURFACE, EGL_NO_SURFACE, m_context); }
    void releaseCurrent() override { eglMakeCurrent(m_display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT); }
    // Trusts GlContext's own record instead of asking EGL: glvnd's eglGetCurrentContext costs about 1 us here
    // (it calls getpid() for fork detection), and makeCurrent runs on every device entry point. Only code that
    // switches EGL contexts on this thread without going through a Facet device can fool this.
    bool isStillCurrent() const override { return true; }

private:
    EGLDisplay m_display;
    EGLContext m_context;
};

}  // namespace

Result<std::unique_ptr<GlContext>> createEglContext(bool debug) {
    EGLDisplay display = eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display == EGL_NO_DISPLAY) return makeError(failure("eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA)"));
    EGLint major = 0, minor = 0;
    if (!eglInitialize(display, &major, &minor)) return makeError(failure("eglInitialize"));
    ++g_displayUsers;
    // From here on a failure must give the display reference back.
    auto fail = [&](std::string message) -> Result<std::unique_ptr<GlContext>> {
        if (--g_displayUsers == 0) eglTerminate(display);
        return makeError(std::move(message));
    };
    const char* extensions = eglQueryString(display, EGL_EXTENSIONS);
    if (!hasExtension(extensions, "EGL_KHR_surfaceless_context"))
        return fail("gl-egl: the EGL display lacks EGL_KHR_surfaceless_context");
    if (!eglBindAPI(EGL_OPENGL_API)) return fail(failure("eglBindAPI(EGL_OPENGL_API)"));

    EGLConfig config = EGL_NO_CONFIG_KHR;
    if (!hasExtension(extensions, "EGL_KHR_no_config_context")) {
        const EGLint configAttribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
        EGLint count = 0;
        if (!eglChooseConfig(display, configAttribs, &config, 1, &count) || count == 0)
            return fail(failure("eglChooseConfig(EGL_OPENGL_BIT)"));
    }
    const EGLint contextAttribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                                     4,
                                     EGL_CONTEXT_MINOR_VERSION,
                                     5,
                                     EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                     EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                     EGL_CONTEXT_OPENGL_DEBUG,
                                     debug ? EGL_TRUE : EGL_FALSE,
                                     EGL_NONE};
    EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, contextAttribs);
    if (context == EGL_NO_CONTEXT) return fail(failure("eglCreateContext(OpenGL 4.5 core)"));
    auto result = std::make_unique<EglContext>(display, context);  // owns the display reference now
    result->makeCurrent();
    if (eglGetCurrentContext() != context) return makeError(failure("eglMakeCurrent(EGL_NO_SURFACE)"));
    return std::unique_ptr<GlContext>(std::move(result));
}

}  // namespace facet::rhi::gl
