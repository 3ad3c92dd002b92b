#pragma once
// The device half of facet-run: a compiled compute program and the inputs the directives gave it become RHI
// objects (block layouts from reflection, parameter blocks, buffers, textures with Slang's content, samplers, a
// compute pipeline); the thread groups asked for (one by default) are dispatched and every `out` buffer is
// read back.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "InputBinder.h"
#include "facet/compiler/Session.h"
#include "facet/rhi/Device.h"

namespace facet::run {

/// The words of one `out` buffer after the dispatch.
struct OutputWords {
    std::string name;
    std::vector<uint32_t> words;
    const compiler::layout::TypeLayout* resource = nullptr;  // the buffer's reflected node, for typed printing
};

/// Runs `program` (its kernel for the device's backend) once with `inputs` on `device` and returns the `out`
/// buffers in directive order. Any failure of the RHI comes back as an error naming the step.
Result<std::vector<OutputWords>> runOnDevice(rhi::Device& device, const compiler::CompiledProgram& program,
                                             const InputBinder& inputs, const std::string& label,
                                             const std::array<uint32_t, 3>& groups = {1, 1, 1});

}  // namespace facet::run
