#pragma once
// The GL driver's own account of a program's buffer layouts: our GL GLSL compiled and linked by the driver on
// a headless GL 4.5 core context (EGL surfaceless or OSMesa), then asked through the program interface queries
// (glGetProgramInterfaceiv / glGetProgramResourceiv) and, for uniforms, glGetUniformIndices +
// glGetActiveUniformsiv as well; the two must agree.
#include <map>
#include <memory>
#include <string>
#include <utility>

#include "DriverMembers.h"
#include "facet/rhi/Types.h"

namespace facet::layoutdriver {

/// A uniform block or storage block by (kind, binding point).
using GlBuffers = std::map<std::pair<BufferKind, uint32_t>, DriverBuffer>;

class GlDriver {
public:
    /// The process's driver for `backend` (GlEgl or GlOsmesa), created on first use and kept; an error with
    /// the platform's message when its context cannot start (the same error on every later call).
    static Result<GlDriver*> forBackend(rhi::Backend backend);
    virtual ~GlDriver() = default;

    /// "gl-egl" or "gl-osmesa".
    virtual const char* name() const = 0;
    /// Compiles `computeSource` as a compute shader, links it and reads every uniform and storage block.
    /// Compile and link failures come back with the driver's log.
    virtual Result<GlBuffers> introspect(const std::string& computeSource) = 0;
};

/// The backends FACET_BACKENDS names (comma-separated; all three when unset). An unknown name aborts the run so
/// a misspelt backend is never skipped silently.
bool backendRequested(rhi::Backend backend);

}  // namespace facet::layoutdriver
