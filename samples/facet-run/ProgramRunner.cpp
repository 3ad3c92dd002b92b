#include "ProgramRunner.h"

#include "WordPrinter.h"

#include "facet/rhi/reflect/ReflectedProgram.h"

namespace facet::run {

namespace {

namespace layout = compiler::layout;

/// The filled, committed blocks of the program plus the buffers they point at (kept for the read-back).
struct DeviceInputs {
    std::vector<rhi::Ref<rhi::ParameterBlock>> blocks;
    std::vector<std::vector<std::vector<rhi::Ref<rhi::Buffer>>>> buffers;  // [block][slot][element]
    std::vector<rhi::Ref<rhi::Texture>> images;  // the storage images and textures, kept alive for the dispatch
    std::vector<rhi::Ref<rhi::Sampler>> samplers;
};

Result<rhi::Ref<rhi::Buffer>> makeBuffer(rhi::Device& device, const SlotContents& contents, bool uniform,
                                         const std::string& label) {
    rhi::BufferDesc desc;
    desc.size = contents.words.size() * 4;
    desc.usage = uniform ? rhi::BufferUsage::Uniform | rhi::BufferUsage::CopyDestination
                         : rhi::BufferUsage::Storage | rhi::BufferUsage::CopySource | rhi::BufferUsage::CopyDestination;
    desc.memory = rhi::MemoryLocation::DeviceLocal;
    desc.label = label;
    return device.createBuffer(desc, contents.words.data());
}

/// A storage image for a RWTexture2D directive: Slang's format names for the formats the RHI has (the format
/// the element type gives when none is written), every texel zero or one.
Result<rhi::Ref<rhi::Texture>> makeStorageImage(rhi::Device& device, const SlotContents& contents,
                                                const layout::SlotLayout& slot, const std::string& label) {
    const compiler::ast::Type* element = slot.resource.type ? slot.resource.type->element : nullptr;
    std::string format = contents.textureFormat;
    if (format.empty() && element) {  // what the shader's element type implies
        const bool isUint = element->scalar == compiler::ast::ScalarKind::UInt;
        const uint32_t n = element->kind == compiler::ast::TypeKind::Vector ? element->cols : 1;
        format = isUint && n == 1 ? "R32Uint" : n == 4 ? "RGBA32Float" : n == 1 ? "R_Float32" : "";
        if (compiler::ast::texelNormOf(slot.resource.type) == compiler::ast::TexelNorm::Unorm)
            format = n == 4 ? "RGBA8Unorm" : "";  // the one normalized format the RHI has
    }
    rhi::TextureDesc desc;
    if (format == "R32Uint" || format == "R32_UINT") desc.format = rhi::Format::R32Uint;
    else if (format == "R_Float32" || format == "R32Float" || format == "R32_FLOAT") desc.format = rhi::Format::R32Float;
    else if (format == "RGBA32Float" || format == "RGBA_Float32") desc.format = rhi::Format::RGBA32Float;
    else if (format == "RGBA8Unorm" || format == "R8G8B8A8_UNORM") desc.format = rhi::Format::RGBA8Unorm;
    else
        return makeError(contents.location + ": error: unsupported RWTexture2D format '" + format +
                         "' (facet-run has R32Uint, R_Float32, RGBA32Float, RGBA8Unorm)");
    desc.width = desc.height = contents.textureSize;
    desc.usage = rhi::TextureUsage::Storage | rhi::TextureUsage::CopyDestination;
    desc.label = label;
    Result<rhi::Ref<rhi::Texture>> texture = device.createTexture(desc);
    if (!texture.ok()) return texture;
    const uint32_t texelWords = rhi::formatTexelSize(desc.format) / 4;
    const uint32_t one = desc.format == rhi::Format::R32Uint      ? 1u
                         : desc.format == rhi::Format::RGBA8Unorm ? 0xFFFFFFFFu  // 1.0 in every 8-bit channel
                                                                  : 0x3F800000u;
    std::vector<uint32_t> texels(size_t(desc.width) * desc.height * texelWords, contents.contentOne ? one : 0u);
    Status written = device.writeTexture(texture.value(), 0, 0, texels.data(), texels.size() * 4);
    if (!written.ok()) return written.error();
    return texture;
}

/// A sampled texture for a TextureSampler2D directive: RGBA8 (so zero and one are exact in every channel a
/// float Sampler2D reads), one mip level, every texel zero or one.
Result<rhi::Ref<rhi::Texture>> makeSampledTexture(rhi::Device& device, const SlotContents& contents,
                                                  const layout::SlotLayout& slot, const std::string& label) {
    const compiler::ast::Type* element = slot.resource.type ? slot.resource.type->element : nullptr;
    if (element && !compiler::ast::isFloatScalar(element->scalar))
        return makeError(contents.location + ": error: facet-run makes TextureSampler2D textures of floats only (" +
                         slot.name + " is a " + compiler::ast::typeName(slot.resource.type) + ")");
    rhi::TextureDesc desc;
    desc.format = rhi::Format::RGBA8Unorm;
    desc.width = desc.height = contents.textureSize;
    desc.usage = rhi::TextureUsage::Sampled | rhi::TextureUsage::CopyDestination;
    desc.label = label;
    Result<rhi::Ref<rhi::Texture>> texture = device.createTexture(desc);
    if (!texture.ok()) return texture;
    std::vector<uint8_t> texels(size_t(desc.width) * desc.height * 4, contents.contentOne ? 255 : 0);
    Status written = device.writeTexture(texture.value(), 0, 0, texels.data(), texels.size());
    if (!written.ok()) return written.error();
    return texture;
}

/// The texel format of a typed buffer's element (Buffer<float>: R32Float ...), the RHI's formats only.
Result<rhi::Format> texelFormatOf(const layout::SlotLayout& slot) {
    using compiler::ast::ScalarKind;
    const compiler::ast::Type* element = slot.resource.type ? slot.resource.type->element : nullptr;
    const uint32_t n = element && element->kind == compiler::ast::TypeKind::Vector ? element->cols : 1;
    const compiler::ast::TexelNorm norm = compiler::ast::texelNormOf(slot.resource.type);
    if (norm == compiler::ast::TexelNorm::Unorm && n == 4) return rhi::Format::RGBA8Unorm;
    if (element && norm == compiler::ast::TexelNorm::None && (n == 1 || n == 4)) {
        switch (element->scalar) {
            case ScalarKind::Float: return n == 1 ? rhi::Format::R32Float : rhi::Format::RGBA32Float;
            case ScalarKind::UInt: return n == 1 ? rhi::Format::R32Uint : rhi::Format::RGBA32Uint;
            case ScalarKind::Int: return n == 1 ? rhi::Format::R32Sint : rhi::Format::RGBA32Sint;
            default: break;
        }
    }
    return makeError("typed buffer '" + slot.name + "' of " + (element ? compiler::ast::typeName(element) : "?") +
                     ": facet-run binds typed buffers of 32-bit scalars and 4-vectors, and of unorm float4, only");
}

/// The blocks of `program` filled with what the directives gave them.
Result<DeviceInputs> createInputs(rhi::Device& device, const rhi::reflect::ReflectedProgram& program,
                                  const InputBinder& inputs) {
    if (inputs.blocks().size() != program.blockLayouts.size())
        return makeError("the inputs fill " + std::to_string(inputs.blocks().size()) + " blocks, the program has " +
                         std::to_string(program.blockLayouts.size()));
    DeviceInputs created;
    for (size_t b = 0; b < program.blockLayouts.size(); ++b) {
        const BlockContents& contents = inputs.blocks()[b];
        const std::string& blockName = contents.block->parameterName;
        auto fail = [&](const std::string& step, const Error& error) {
            return makeError("block '" + blockName + "': " + step + ": " + error.message);
        };
        Result<rhi::Ref<rhi::ParameterBlock>> block = device.createParameterBlock(program.blockLayouts[b]);
        if (!block.ok()) return fail("createParameterBlock", block.error());
        if (!contents.uniformData.empty()) {
            Status written =
                block.value()->setUniformBytes(0, contents.uniformData.data(), contents.uniformData.size());
            if (!written.ok()) return fail("uniform data", written.error());
        }
        std::vector<std::vector<rhi::Ref<rhi::Buffer>>> slotBuffers;
        const std::vector<layout::SlotLayout>& slots = contents.block->layout.slots;
        for (uint32_t s = 0; s < slots.size(); ++s) {
            bool uniform = slots[s].kind == layout::SlotKind::UniformBuffer;
            std::vector<rhi::Ref<rhi::Buffer>> elements;
            for (uint32_t e = 0; e < contents.slots[s].size(); ++e) {
                std::string label = blockName + "." + slots[s].name +
                                    (slots[s].count > 1 ? "[" + std::to_string(e) + "]" : std::string());
                if (slots[s].kind == layout::SlotKind::CombinedTextureSampler) {
                    const SlotContents& given = contents.slots[s][e];
                    Result<rhi::Ref<rhi::Texture>> texture = makeSampledTexture(device, given, slots[s], label);
                    if (!texture.ok()) return texture.error();
                    rhi::SamplerDesc samplerDesc;
                    const rhi::Filter filter = given.pointFilter ? rhi::Filter::Nearest : rhi::Filter::Linear;
                    samplerDesc.minFilter = samplerDesc.magFilter = filter;
                    samplerDesc.mipFilter = rhi::Filter::Nearest;
                    Result<rhi::Ref<rhi::Sampler>> sampler = device.createSampler(samplerDesc);
                    if (!sampler.ok()) return fail("sampler of '" + label + "'", sampler.error());
                    Status bound = block.value()->setCombined(s, texture.value(), sampler.value(), e);
                    if (!bound.ok()) return fail("binding '" + label + "'", bound.error());
                    created.images.push_back(texture.value());
                    created.samplers.push_back(sampler.value());
                    elements.push_back(nullptr);
                    continue;
                }
                if (slots[s].kind == layout::SlotKind::StorageImage) {
                    Result<rhi::Ref<rhi::Texture>> image = makeStorageImage(device, contents.slots[s][e], slots[s], label);
                    if (!image.ok()) return image.error();
                    Status bound = block.value()->setStorageImage(s, image.value());
                    if (!bound.ok()) return fail("binding '" + label + "'", bound.error());
                    created.images.push_back(image.value());
                    elements.push_back(nullptr);
                    continue;
                }
                Result<rhi::Ref<rhi::Buffer>> buffer = makeBuffer(device, contents.slots[s][e], uniform, label);
                if (!buffer.ok()) return fail("buffer '" + label + "'", buffer.error());
                const bool texels = slots[s].kind == layout::SlotKind::UniformTexelBuffer ||
                                    slots[s].kind == layout::SlotKind::StorageTexelBuffer;
                Result<rhi::Format> format = texels ? texelFormatOf(slots[s]) : Result<rhi::Format>(rhi::Format::Undefined);
                if (!format.ok()) return fail("binding '" + label + "'", format.error());
                Status bound = texels    ? block.value()->setTexelBuffer(s, buffer.value(), format.value(), 0, 0, e)
                               : uniform ? block.value()->setUniformBuffer(s, buffer.value(), 0, 0, e)
                                         : block.value()->setStorageBuffer(s, buffer.value(), 0, 0, e);
                if (!bound.ok()) return fail("binding '" + label + "'", bound.error());
                elements.push_back(buffer.value());
            }
            slotBuffers.push_back(std::move(elements));
        }
        Status committed = block.value()->commit();
        if (!committed.ok()) return fail("commit", committed.error());
        created.blocks.push_back(block.value());
        created.buffers.push_back(std::move(slotBuffers));
    }
    return created;
}

}  // namespace

Result<std::vector<OutputWords>> runOnDevice(rhi::Device& device, const compiler::CompiledProgram& program,
                                             const InputBinder& inputs, const std::string& label) {
    Result<rhi::reflect::ReflectedProgram> reflected = rhi::reflect::createProgram(device, program, label);
    if (!reflected.ok()) return reflected.error();
    if (!reflected.value().compute) return makeError("the compiled program is not a compute kernel");
    Result<DeviceInputs> created = createInputs(device, reflected.value(), inputs);
    if (!created.ok()) return created.error();
    Result<rhi::Ref<rhi::Pipeline>> pipeline = device.createComputePipeline({reflected.value().program, label});
    if (!pipeline.ok()) return makeError("createComputePipeline: " + pipeline.error().message);

    std::unique_ptr<rhi::CommandEncoder> encoder = device.createCommandEncoder();
    encoder->setPipeline(pipeline.value());
    for (uint32_t b = 0; b < created.value().blocks.size(); ++b) encoder->setBlock(b, created.value().blocks[b]);
    encoder->dispatch(1, 1, 1);  // one group of the entry point's [numthreads] size
    Result<rhi::Ref<rhi::CommandList>> list = encoder->finish();
    if (!list.ok()) return makeError("recording the dispatch: " + list.error().message);
    Result<uint64_t> submitted = device.submit(list.value());
    if (!submitted.ok()) return makeError("submit: " + submitted.error().message);
    Status waited = device.waitIdle();
    if (!waited.ok()) return makeError("wait: " + waited.error().message);

    std::vector<OutputWords> outputs;
    for (const OutputBuffer& out : inputs.outputs()) {
        const rhi::Ref<rhi::Buffer>& buffer = created.value().buffers[out.block][out.slot][out.element];
        Result<std::vector<uint8_t>> bytes = device.readBuffer(buffer, 0, buffer->size());
        if (!bytes.ok()) return makeError("reading back '" + out.name + "': " + bytes.error().message);
        outputs.push_back({out.name, wordsOf(bytes.value())});
    }
    return outputs;
}

}  // namespace facet::run
