// SPIRV-Tools' optimizer behind facetc -O1..-O3 (CodeOptions::optimizationLevel).
#include <spirv-tools/optimizer.hpp>

#include "facet/glslang/GlslToSpirv.h"

namespace facet::glsl {

Result<std::vector<uint32_t>> optimizeSpirv(const std::vector<uint32_t>& words, int level) {
    if (level <= 0) return words;
    if (level > 3) return makeError("optimization level " + std::to_string(level) + " (expected 0 to 3)");
    spvtools::Optimizer optimizer(SPV_ENV_VULKAN_1_3);
    std::string log;
    optimizer.SetMessageConsumer([&log](spv_message_level_t level, const char*, const spv_position_t& position,
                                        const char* message) {
        if (level <= SPV_MSG_ERROR) log += "word " + std::to_string(position.index) + ": " + message + "\n";
    });
    optimizer.RegisterPerformancePasses();
    if (level >= 3) optimizer.RegisterSizePasses();
    std::vector<uint32_t> optimized;
    spvtools::OptimizerOptions options;
    options.set_run_validator(false);  // the caller validates what it keeps (CodeOptions::validateSpirv)
    if (!optimizer.Run(words.data(), words.size(), &optimized, options))
        return makeError("the SPIR-V optimizer failed:\n" + log);
    return optimized;
}

}  // namespace facet::glsl
