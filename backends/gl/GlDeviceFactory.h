#pragma once
// Entry point of the OpenGL 4.5 backend, used only by backends/DeviceFactory.cpp.
#include <memory>

#include "facet/rhi/Device.h"

namespace facet::rhi::gl {

/// Creates a GL 4.5 core device on an EGL surfaceless context (Backend::GlEgl) or an OSMesa context
/// (Backend::GlOsmesa), or on the window's context when desc.window is set. Fails with a message when the
/// platform, the context or GL 4.5 core is not available.
Result<std::unique_ptr<Device>> createGlDevice(const DeviceDesc& desc);

}  // namespace facet::rhi::gl
