#pragma once
// Optional on-screen output through GLFW. A window exists only when a display does (X11; under xvfb-run in
// tests); everything else in Facet is headless. Create the window first, then pass window.handle() as
// DeviceDesc::window, render into a texture and call Device::present(texture).
#include <cstdint>
#include <string>

#include "facet/common/Result.h"
#include "facet/rhi/Types.h"

struct GLFWwindow;

namespace facet::rhi {

class Window {
public:
    /// Opens a window whose surface fits the backend: no client API for Vulkan, an EGL GL 4.5 core context
    /// for gl-egl. gl-osmesa renders off screen only and is refused with a message.
    static Result<Window> open(Backend backend, uint32_t width, uint32_t height, const std::string& title);
    /// True when glfwInit succeeds, i.e. a display is reachable.
    static bool displayAvailable();

    Window(Window&& other) noexcept : m_window(other.m_window) { other.m_window = nullptr; }
    Window& operator=(Window&& other) noexcept;
    ~Window();

    void* handle() const { return m_window; }
    bool shouldClose() const;
    void pollEvents() const;

private:
    explicit Window(GLFWwindow* window) : m_window(window) {}
    GLFWwindow* m_window = nullptr;
};

}  // namespace facet::rhi
