// gl-egl with a window: the device uses the GL context GLFW created for the window (rhi/Window.h asks for an
// EGL GL 4.5 core context). The window is the application's; the device never destroys it.
#include <GLFW/glfw3.h>

#include "GlContext.h"

namespace facet::rhi::gl {

namespace {

GlProc glfwLoader(const char* name) { return reinterpret_cast<GlProc>(glfwGetProcAddress(name)); }

class GlfwContext final : public GlContext {
public:
    explicit GlfwContext(GLFWwindow* window) : m_window(window) {}
    const char* platformName() const override { return "gl-egl"; }
    GlGetProcAddress procAddressLoader() const override { return &glfwLoader; }
    bool hasWindow() const override { return true; }
    void windowFramebufferSize(int& width, int& height) const override {
        glfwGetFramebufferSize(m_window, &width, &height);
    }
    void swapBuffers() override { glfwSwapBuffers(m_window); }
    bool madeCurrent() const { return glfwGetCurrentContext() == m_window; }

protected:
    void makeCurrentImpl() override { glfwMakeContextCurrent(m_window); }
    void releaseCurrent() override { glfwMakeContextCurrent(nullptr); }
    bool isStillCurrent() const override { return glfwGetCurrentContext() == m_window; }

private:
    GLFWwindow* m_window;
};

}  // namespace

Result<std::unique_ptr<GlContext>> createGlfwContext(void* window) {
    auto* glfwWindow = static_cast<GLFWwindow*>(window);
    if (glfwGetWindowAttrib(glfwWindow, GLFW_CLIENT_API) == GLFW_NO_API)
        return makeError("gl-egl: the window has no GL context (it was opened for Vulkan)");
    auto result = std::make_unique<GlfwContext>(glfwWindow);
    result->makeCurrent();
    if (!result->madeCurrent()) return makeError("gl-egl: glfwMakeContextCurrent on the window failed");
    return std::unique_ptr<GlContext>(std::move(result));
}

}  // namespace facet::rhi::gl
