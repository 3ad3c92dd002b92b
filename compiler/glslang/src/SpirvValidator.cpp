#include <spirv-tools/libspirv.hpp>

#include "facet/glslang/GlslToSpirv.h"

namespace facet::glsl {

Status validateSpirv(const std::vector<uint32_t>& words) {
    spvtools::SpirvTools tools(SPV_ENV_VULKAN_1_3);
    std::string log;
    tools.SetMessageConsumer([&log](spv_message_level_t, const char*, const spv_position_t& position,
                                    const char* message) {
        log += "word " + std::to_string(position.index) + ": " + message + "\n";
    });
    if (!tools.Validate(words)) return makeError("SPIR-V validation failed:\n" + log);
    return {};
}

}  // namespace facet::glsl
