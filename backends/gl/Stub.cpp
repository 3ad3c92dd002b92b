#include "GlDeviceFactory.h"
namespace facet::rhi::gl {
Result<std::unique_ptr<Device>> createGlDevice(const DeviceDesc&) { return makeError("gl: not built yet"); }
}
