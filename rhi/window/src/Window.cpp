#include "facet/rhi/Window.h"

#include <GLFW/glfw3.h>

namespace facet::rhi {

namespace {
int g_glfwUsers = 0;  // windows alive; GLFW is terminated when the last one closes

std::string g_glfwError;  // GLFW's last error, for the message of a failed open

bool initGlfw() {
    glfwSetErrorCallback([](int code, const char* text) { g_glfwError = std::to_string(code) + ": " + text; });
    if (g_glfwUsers == 0 && !glfwInit()) return false;
    ++g_glfwUsers;
    return true;
}

void releaseGlfw() {
    if (--g_glfwUsers == 0) glfwTerminate();
}
}  // namespace

bool Window::displayAvailable() {
    if (!initGlfw()) return false;
    releaseGlfw();
    return true;
}

Result<Window> Window::open(Backend backend, uint32_t width, uint32_t height, const std::string& title) {
    if (backend == Backend::GlOsmesa)
        return makeError("window: gl-osmesa renders off screen only; use --backend gl-egl or vulkan for a window");
    if (!initGlfw()) return makeError("window: glfwInit failed (no display; run under xvfb-run or set DISPLAY): GLFW error " +
                         g_glfwError);
    glfwDefaultWindowHints();
    glfwWindowHint(GLFW_RESIZABLE, GLFW_FALSE);
    if (backend == Backend::Vulkan) {
        glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
    } else {
        glfwWindowHint(GLFW_CLIENT_API, GLFW_OPENGL_API);
        glfwWindowHint(GLFW_CONTEXT_CREATION_API, GLFW_EGL_CONTEXT_API);
        glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
        glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
        glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
        glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
        glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, GLFW_TRUE);
    }
    GLFWwindow* window = glfwCreateWindow(int(width), int(height), title.c_str(), nullptr, nullptr);
    if (!window) {
        const char* reason = nullptr;
        glfwGetError(&reason);
        releaseGlfw();
        return makeError(std::string("window: glfwCreateWindow failed: ") + (reason ? reason : "unknown reason"));
    }
    return Window(window);
}

Window& Window::operator=(Window&& other) noexcept {
    if (this != &other) {
        this->~Window();
        m_window = other.m_window;
        other.m_window = nullptr;
    }
    return *this;
}

Window::~Window() {
    if (m_window) {
        glfwDestroyWindow(m_window);
        m_window = nullptr;
        releaseGlfw();
    }
}

bool Window::shouldClose() const { return glfwWindowShouldClose(m_window); }
void Window::pollEvents() const { glfwPollEvents(); }

}  // namespace facet::rhi
