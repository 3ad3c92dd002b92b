#pragma once
// Finds the conditional branches of a SPIR-V module whose condition depends on block data alone: values read
// from Uniform or PushConstant storage, combined only with constants (no input, no texture, no phi). Such a
// branch is what lavapipe (Mesa 22.3) calls an "inlinable uniform": when the branch on the block's values would
// remove most of the shader, it compiles the shader again with those values at every descriptor-set bind,
// which cost facet-render's blocks design about 10 ms per draw (docs/shaderlib.md, "Branches on block data").
//
// The module is first run through SPIRV-Tools' performance passes (inlining, local loads and stores to SSA,
// constant folding, small branches to selects), so that the question is asked of roughly what a driver's own
// optimizer sees rather than of glslang's copies into function-local variables.
#include <cstdint>
#include <string>
#include <vector>

#include "facet/common/Result.h"

namespace facet::shaderlib::testing {

/// One branch on block data alone: the instruction ("OpBranchConditional" or "OpSwitch"), the result id of its
/// condition, how many instructions it selects between (up to its merge block), and the names of the block
/// variables (or their block types) the condition reads.
struct BlockDataBranch {
    std::string instruction;
    uint32_t conditionId = 0;
    uint32_t regionInstructions = 0;
    std::vector<std::string> blocks;
};

/// Drivers turn a branch over a few instructions into a select (NIR's peephole select takes up to 8 of its
/// own), so only larger regions keep a branch a driver could specialize away.
constexpr uint32_t kDefaultMinimumRegion = 16;

/// The optimized module's conditional branches that depend on block data alone and select between at least
/// `minimumRegion` instructions; an error when SPIRV-Tools cannot optimize the module.
Result<std::vector<BlockDataBranch>> findBranchesOnBlockData(const std::vector<uint32_t>& spirv,
                                                             uint32_t minimumRegion = kDefaultMinimumRegion);

/// "OpBranchConditional on %12 (reads material, lights)" for a failure message.
std::string describe(const BlockDataBranch& branch);

}  // namespace facet::shaderlib::testing
