#include "ProgramVk.h"

#include <cstring>

#include "DeviceVk.h"
#include "facet/glslang/GlslToSpirv.h"

namespace facet::rhi::vk {

namespace {
constexpr uint32_t kSpirvMagic = 0x07230203;
constexpr uint32_t kOpEntryPoint = 15;

uint32_t executionModelOf(ShaderStage stage) {
    switch (stage) {
        case ShaderStage::Vertex: return 0;    // Vertex
        case ShaderStage::Fragment: return 4;  // Fragment
        case ShaderStage::Compute: return 5;   // GLCompute
    }
    return ~0u;
}
}  // namespace

Status checkSpirv(const std::vector<uint32_t>& words, ShaderStage stage, const std::string& entryPoint,
                  bool fullValidation) {
    // A std::vector<uint32_t> is always whole words; what can still be wrong is the header and the stream.
    if (words.size() < 5) return makeError("SPIR-V code of " + std::to_string(words.size()) + " words is too short");
    if (words[0] != kSpirvMagic) {
        if (words[0] == 0x03022307) return makeError("SPIR-V code is byte-swapped (wrong endianness)");
        return makeError("not SPIR-V code: the first word is not the magic number 0x07230203");
    }
    bool found = false;
    for (size_t i = 5; i < words.size();) {
        uint32_t wordCount = words[i] >> 16, opcode = words[i] & 0xffff;
        if (wordCount == 0 || i + wordCount > words.size())
            return makeError("malformed SPIR-V: instruction at word " + std::to_string(i) + " overruns the module");
        if (opcode == kOpEntryPoint && wordCount >= 4 && words[i + 1] == executionModelOf(stage)) {
            const char* name = reinterpret_cast<const char*>(&words[i + 3]);
            size_t maxLength = size_t(wordCount - 3) * 4;
            if (strnlen(name, maxLength) < maxLength && entryPoint == name) found = true;
        }
        i += wordCount;
    }
    if (!found)
        return makeError("SPIR-V code has no " + std::string(shaderStageName(stage)) + " entry point named '" +
                         entryPoint + "'");
    if (fullValidation) {
        Status valid = facet::glsl::validateSpirv(words);
        if (!valid.ok()) {
            std::string message = valid.error().message;
            while (!message.empty() && (message.back() == '\n' || message.back() == ' ')) message.pop_back();
            return makeError(message);
        }
    }
    return {};
}

ProgramVk::ProgramVk(DeviceVk& device, const ProgramDesc& desc) : ShaderProgram(device, desc), m_deviceVk(device) {}

ProgramVk::~ProgramVk() {
    for (VkShaderModule module : m_modules) vkDestroyShaderModule(m_deviceVk.vkDevice(), module, nullptr);
}

Status ProgramVk::init() {
    const std::string what = "createProgram '" + m_desc.label + "'";
    for (const ShaderStageDesc& stage : m_desc.stages) {
        Status checked = checkSpirv(stage.spirv, stage.stage, stage.entryPoint, m_deviceVk.validationEnabled());
        if (!checked.ok())
            return makeError(what + ": " + std::string(shaderStageName(stage.stage)) + " stage: " +
                             checked.error().message);
    }
    for (const ShaderStageDesc& stage : m_desc.stages) {
        VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
        info.codeSize = stage.spirv.size() * sizeof(uint32_t);
        info.pCode = stage.spirv.data();
        VkShaderModule module = VK_NULL_HANDLE;
        FACET_VK_TRY(what, vkCreateShaderModule(m_deviceVk.vkDevice(), &info, nullptr, &module));
        m_modules.push_back(module);
        VkPipelineShaderStageCreateInfo stageInfo{VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
        stageInfo.stage = toVkShaderStage(stage.stage);
        stageInfo.module = module;
        stageInfo.pName = stage.entryPoint.c_str();
        m_stageInfos.push_back(stageInfo);
    }
    Result<std::shared_ptr<PipelineLayoutVk>> layout = m_deviceVk.pipelineLayout(m_desc.blocks, what);
    if (!layout.ok()) return layout.error();
    m_pipelineLayout = std::move(layout.value());
    return {};
}

}  // namespace facet::rhi::vk
