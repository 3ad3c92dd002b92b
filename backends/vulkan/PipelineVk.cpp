#include "PipelineVk.h"

#include <cstring>
#include <vector>

#include "DeviceVk.h"
#include "ProgramVk.h"

namespace facet::rhi::vk {

PipelineVk::PipelineVk(DeviceVk& device, const GraphicsPipelineDesc& desc) : Pipeline(device, desc), m_deviceVk(device) {}

PipelineVk::PipelineVk(DeviceVk& device, const ComputePipelineDesc& desc)
    : Pipeline(device, desc), m_deviceVk(device), m_bindPoint(VK_PIPELINE_BIND_POINT_COMPUTE) {}

PipelineVk::~PipelineVk() {
    if (m_pipeline) vkDestroyPipeline(m_deviceVk.vkDevice(), m_pipeline, nullptr);
}

Status PipelineVk::initGraphics() {
    const GraphicsPipelineDesc& g = m_graphics;
    const std::string what = "createGraphicsPipeline '" + g.label + "'";
    const auto& program = static_cast<const ProgramVk&>(*m_program);
    m_layout = program.pipelineLayout();
    m_blockMask = (1u << program.blockCount()) - 1;

    std::vector<VkVertexInputBindingDescription> bindings;
    for (uint32_t i = 0; i < g.vertexBuffers.size(); ++i)
        bindings.push_back({i, g.vertexBuffers[i].stride,
                            g.vertexBuffers[i].perInstance ? VK_VERTEX_INPUT_RATE_INSTANCE : VK_VERTEX_INPUT_RATE_VERTEX});
    std::vector<VkVertexInputAttributeDescription> attributes;
    for (const VertexAttributeDesc& a : g.attributes)
        attributes.push_back({a.location, a.bufferIndex, toVkVertexFormat(a.format), a.offset});
    VkPipelineVertexInputStateCreateInfo vertexInput{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
    vertexInput.vertexBindingDescriptionCount = uint32_t(bindings.size());
    vertexInput.pVertexBindingDescriptions = bindings.data();
    vertexInput.vertexAttributeDescriptionCount = uint32_t(attributes.size());
    vertexInput.pVertexAttributeDescriptions = attributes.data();

    VkPipelineInputAssemblyStateCreateInfo inputAssembly{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
    inputAssembly.topology = toVkTopology(g.topology);

    VkPipelineViewportStateCreateInfo viewport{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
    viewport.viewportCount = 1;
    viewport.scissorCount = 1;

    VkPipelineRasterizationStateCreateInfo raster{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
    raster.polygonMode = VK_POLYGON_MODE_FILL;
    raster.cullMode = toVkCullMode(g.raster.cull);
    raster.frontFace = toVkFrontFace(g.raster.frontFace);
    raster.lineWidth = 1.0f;

    VkPipelineMultisampleStateCreateInfo multisample{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
    multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;

    VkPipelineDepthStencilStateCreateInfo depth{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
    depth.depthTestEnable = g.depth.testEnable;
    depth.depthWriteEnable = g.depth.writeEnable;
    // Writing without testing is expressed as an always-passing test: Vulkan writes depth only when testing.
    depth.depthCompareOp = g.depth.testEnable ? toVkCompareOp(g.depth.compare) : VK_COMPARE_OP_ALWAYS;
    if (g.depth.writeEnable && !g.depth.testEnable) depth.depthTestEnable = VK_TRUE;

    std::vector<VkPipelineColorBlendAttachmentState> blends(g.colorFormats.size());
    std::vector<VkFormat> colorFormats;
    for (size_t i = 0; i < g.colorFormats.size(); ++i) {
        VkFormat format = toVkFormat(g.colorFormats[i]);
        colorFormats.push_back(format);
        VkPipelineColorBlendAttachmentState& b = blends[i];
        b.colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_B_BIT |
                           VK_COLOR_COMPONENT_A_BIT;
        if (i >= g.blend.size() || !g.blend[i].enable) continue;
        if (!(m_deviceVk.formatFeatures(format) & VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BLEND_BIT))
            return makeError("vulkan: " + what + ": color target " + std::to_string(i) + " format " +
                             std::string(formatName(g.colorFormats[i])) + " cannot be blended");
        const BlendDesc& d = g.blend[i];
        b.blendEnable = VK_TRUE;
        b.srcColorBlendFactor = toVkBlendFactor(d.srcColor);
        b.dstColorBlendFactor = toVkBlendFactor(d.dstColor);
        b.colorBlendOp = toVkBlendOp(d.colorOp);
        b.srcAlphaBlendFactor = toVkBlendFactor(d.srcAlpha);
        b.dstAlphaBlendFactor = toVkBlendFactor(d.dstAlpha);
        b.alphaBlendOp = toVkBlendOp(d.alphaOp);
    }
    if (!m_deviceVk.independentBlendEnabled())
        for (size_t i = 1; i < blends.size(); ++i)
            if (std::memcmp(&blends[i], &blends[0], sizeof(blends[0])) != 0)
                return makeError("vulkan: " + what + ": color targets blend differently, and the device lacks "
                                 "the independentBlend feature");
    VkPipelineColorBlendStateCreateInfo blend{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
    blend.attachmentCount = uint32_t(blends.size());
    blend.pAttachments = blends.data();

    const VkDynamicState dynamicStates[] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
    VkPipelineDynamicStateCreateInfo dynamic{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
    dynamic.dynamicStateCount = 2;
    dynamic.pDynamicStates = dynamicStates;

    VkPipelineRenderingCreateInfo rendering{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
    rendering.colorAttachmentCount = uint32_t(colorFormats.size());
    rendering.pColorAttachmentFormats = colorFormats.data();
    rendering.depthAttachmentFormat = toVkFormat(g.depthFormat);

    VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
    info.pNext = &rendering;
    info.stageCount = uint32_t(program.stageInfos().size());
    info.pStages = program.stageInfos().data();
    info.pVertexInputState = &vertexInput;
    info.pInputAssemblyState = &inputAssembly;
    info.pViewportState = &viewport;
    info.pRasterizationState = &raster;
    info.pMultisampleState = &multisample;
    info.pDepthStencilState = g.depthFormat != Format::Undefined ? &depth : nullptr;
    info.pColorBlendState = &blend;
    info.pDynamicState = &dynamic;
    info.layout = m_layout;
    FACET_VK_TRY(what, vkCreateGraphicsPipelines(m_deviceVk.vkDevice(), VK_NULL_HANDLE, 1, &info, nullptr, &m_pipeline));
    return {};
}

Status PipelineVk::initCompute(const std::string& label) {
    const auto& program = static_cast<const ProgramVk&>(*m_program);
    m_layout = program.pipelineLayout();
    m_blockMask = (1u << program.blockCount()) - 1;
    VkComputePipelineCreateInfo info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
    info.stage = program.stageInfos()[0];
    info.layout = m_layout;
    FACET_VK_TRY("createComputePipeline '" + label + "'",
                 vkCreateComputePipelines(m_deviceVk.vkDevice(), VK_NULL_HANDLE, 1, &info, nullptr, &m_pipeline));
    return {};
}

}  // namespace facet::rhi::vk
