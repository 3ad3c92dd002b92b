#pragma once
// A small SPIR-V reader for the layout decorations of a module's uniform and storage blocks (Offset,
// ArrayStride, MatrixStride, RowMajor/ColMajor), independent of glslang's own reflection so the test checks the
// words a Vulkan driver consumes.
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include "DriverMembers.h"

namespace facet::layoutdriver {

/// Every Block / BufferBlock variable of the module by (descriptor set, binding): its members flattened by
/// name ("gShape.lights[1].position", "data[0].x"), array elements included, with their decorations.
std::map<std::pair<uint32_t, uint32_t>, DriverBuffer> spirvBuffers(const std::vector<uint32_t>& words);

}  // namespace facet::layoutdriver
