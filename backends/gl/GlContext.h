#pragma once
// A GL 4.5 core context from one platform: EGL surfaceless (gl-egl), OSMesa (gl-osmesa), or the context of a
// GLFW window (gl-egl with DeviceDesc::window). The device owns it; every GL call of the device and of its
// objects happens with it current. Headless contexts render only into FBOs; only the window one can present.
// This header includes no GL header.
#include <cstdint>
#include <memory>

#include "facet/common/Result.h"

namespace facet::rhi::gl {

/// A GL entry-point lookup (eglGetProcAddress, OSMesaGetProcAddress, glfwGetProcAddress behind one type).
/// Declared here rather than with the GL headers so platform files can include their own headers
/// (osmesa.h pulls in GL/gl.h, which clashes with GL/glcorearb.h).
using GlProc = void (*)();
using GlGetProcAddress = GlProc (*)(const char* name);

class GlContext {
public:
    virtual ~GlContext() {
        if (s_current == this) s_current = nullptr;
    }
    GlContext(const GlContext&) = delete;
    GlContext& operator=(const GlContext&) = delete;

    /// "gl-egl" or "gl-osmesa": prefixes error messages.
    virtual const char* platformName() const = 0;
    virtual GlGetProcAddress procAddressLoader() const = 0;

    /// Makes the context current unless it already is. Cheap when nothing changed (the per-call path of every
    /// device entry point). Switching between our contexts first releases the previous one: EGL and OSMesa
    /// can share Mesa's GL dispatch (libglapi), so two "current" contexts at once could send calls to the
    /// wrong one.
    void makeCurrent() {
        if (s_current == this && isStillCurrent()) return;
        if (s_current && s_current != this) s_current->releaseCurrent();
        makeCurrentImpl();
        s_current = this;
    }

    /// Presentation (window contexts only): the size of the default framebuffer and the buffer swap.
    virtual bool hasWindow() const { return false; }
    virtual void windowFramebufferSize(int& width, int& height) const { width = height = 0; }
    virtual void swapBuffers() {}

protected:
    GlContext() = default;
    virtual void makeCurrentImpl() = 0;
    virtual void releaseCurrent() = 0;
    /// Whether the platform still has this context current (someone else, e.g. the application through
    /// GLFW, may have switched contexts behind the device's back).
    virtual bool isStillCurrent() const = 0;

private:
    inline static thread_local GlContext* s_current = nullptr;
};

/// EGL_PLATFORM_SURFACELESS_MESA display, desktop GL 4.5 core context (debug flag when `debug`), current with
/// EGL_NO_SURFACE. Fails with a message naming the EGL call that failed.
Result<std::unique_ptr<GlContext>> createEglContext(bool debug);
/// OSMesa core-profile 4.5 context, current on a small private buffer.
Result<std::unique_ptr<GlContext>> createOsMesaContext(bool debug);
/// The context of an existing GLFW window (not owned); present swaps its buffers.
Result<std::unique_ptr<GlContext>> createGlfwContext(void* window);

}  // namespace facet::rhi::gl
