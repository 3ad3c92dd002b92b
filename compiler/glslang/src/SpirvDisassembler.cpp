#include <spirv-tools/libspirv.hpp>

#include "facet/glslang/GlslToSpirv.h"

namespace facet::glsl {

Result<std::string> disassembleSpirv(const std::vector<uint32_t>& words) {
    spvtools::SpirvTools tools(SPV_ENV_VULKAN_1_3);
    std::string log;
    tools.SetMessageConsumer(
        [&log](spv_message_level_t, const char*, const spv_position_t& position, const char* message) {
            log += "word " + std::to_string(position.index) + ": " + message + "\n";
        });
    std::string text;
    if (!tools.Disassemble(words, &text, SPV_BINARY_TO_TEXT_OPTION_FRIENDLY_NAMES | SPV_BINARY_TO_TEXT_OPTION_INDENT))
        return makeError("SPIR-V disassembly failed:\n" + log);
    return text;
}

}  // namespace facet::glsl
