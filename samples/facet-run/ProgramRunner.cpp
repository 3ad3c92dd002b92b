#include "ProgramRunner.h"

#include "TextureContent.h"
#include "WordPrinter.h"

#include "facet/rhi/reflect/ReflectedProgram.h"

namespace facet::run {

namespace {

namespace layout = compiler::layout;

/// The filled, committed blocks of the program plus the buffers they point at (kept for the read-back).
struct DeviceInputs {
    std::vector<rhi::Ref<rhi::ParameterBlock>> blocks;
    std::vector<std::vector<std::vector<rhi::Ref<rhi::Buffer>>>> buffers;  // [block][slot][element]
    std::vector<rhi::Ref<rhi::Texture>> images;  // the textures and storage images, kept alive for the dispatch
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

/// The RHI format of a texture directive: the one written (Slang's names), else for a storage image the one its
/// element type implies (the GLSL image format the compiler declares), else Slang's default R8G8B8A8_UNORM.
Result<rhi::Format> textureFormat(const SlotContents& contents, const layout::SlotLayout& slot) {
    const TextureInput& texture = contents.textureInput;
    if (texture.format.empty() && texture.writable) {
        const compiler::ast::Type* element = slot.resource.type ? slot.resource.type->element : nullptr;
        if (element) {
            const bool isUint = element->scalar == compiler::ast::ScalarKind::UInt;
            const uint32_t n = element->kind == compiler::ast::TypeKind::Vector ? element->cols : 1;
            // RWTexture2D<unorm float4>: the compiler declares rgba8, so the image is RGBA8Unorm.
            const compiler::ast::TexelNorm norm = compiler::ast::texelNormOf(slot.resource.type);
            if (norm == compiler::ast::TexelNorm::Unorm && n == 4) return rhi::Format::RGBA8Unorm;
            if (norm != compiler::ast::TexelNorm::None)
                return makeError(contents.location + ": error: the RHI has no image format for " +
                                 compiler::ast::typeName(slot.resource.type) + " (unorm float4 only)");
            if (isUint && n == 1) return rhi::Format::R32Uint;
            if (!isUint && n == 1) return rhi::Format::R32Float;
            if (!isUint && n == 4) return rhi::Format::RGBA32Float;
        }
    }
    rhi::Format format = formatFromSlangName(texture.format);
    if (format == rhi::Format::Undefined)
        return makeError(contents.location + ": error: unsupported " + texture.kindName + " format '" + texture.format +
                         "' (facet-run has R8G8B8A8_UNORM, R8G8B8A8_UNORM_SRGB, R16G16B16A16_FLOAT, "
                         "R32G32B32A32_FLOAT, R32_FLOAT, R32_UINT)");
    return format;
}

/// A texture or storage image for a texture directive, holding the content Slang's harness gives it.
Result<rhi::Ref<rhi::Texture>> makeTexture(rhi::Device& device, const SlotContents& contents,
                                           const layout::SlotLayout& slot, const std::string& label) {
    const TextureInput& texture = contents.textureInput;
    auto fail = [&](const std::string& message) { return makeError(contents.location + ": error: " + message); };
    if (texture.dimension != 2 || texture.arrayLength > 0)
        return fail(texture.kindName + (texture.arrayLength ? " with arrayLength" : "") +
                    ": the RHI makes 2D and cube textures only");
    Result<rhi::Format> format = textureFormat(contents, slot);
    if (!format.ok()) return format.error();
    // `depth` (Slang's option) makes a depth texture: D32_FLOAT, its content the red channel as a float.
    if (texture.depth) {
        if (texture.writable || texture.cube || (!texture.format.empty() && format.value() != rhi::Format::Depth32Float))
            return fail("a depth texture is a Texture2D of format D32_FLOAT");
        format = rhi::Format::Depth32Float;
    }
    rhi::TextureDesc desc;
    desc.type = texture.cube ? rhi::TextureType::TextureCube : rhi::TextureType::Texture2D;
    desc.format = format.value();
    desc.width = desc.height = texture.size;
    // A storage image is bound at level 0 only, so one level holds all the shader sees.
    desc.mipLevels = texture.writable ? 1 : mipLevelCount(texture);
    desc.usage = (texture.writable ? rhi::TextureUsage::Storage : rhi::TextureUsage::Sampled) |
                 rhi::TextureUsage::CopyDestination;
    desc.label = label;
    Result<std::vector<TextureImage>> images = makeTextureImages(texture, desc.format, desc.mipLevels);
    if (!images.ok()) return fail(images.error().message);
    Result<rhi::Ref<rhi::Texture>> created = device.createTexture(desc);
    if (!created.ok()) return created;
    for (const TextureImage& image : images.value()) {
        Status written = device.writeTexture(created.value(), image.mip, image.layer, image.bytes.data(), image.bytes.size());
        if (!written.ok()) return written.error();
    }
    return created;
}

/// Slang's harness sampler: linear filtering (point with filteringMode=point), wrap addressing; a comparison
/// sampler compares with Less.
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

Result<rhi::Ref<rhi::Sampler>> makeSampler(rhi::Device& device, const SlotContents& contents, const std::string& label) {
    rhi::SamplerDesc desc;
    desc.minFilter = desc.magFilter = desc.mipFilter = contents.pointFiltering ? rhi::Filter::Nearest : rhi::Filter::Linear;
    desc.addressU = desc.addressV = desc.addressW = rhi::AddressMode::Repeat;
    desc.compareEnable = contents.depthCompare;
    desc.compareOp = rhi::CompareOp::Less;
    desc.label = label;
    return device.createSampler(desc);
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
                if (slots[s].kind == layout::SlotKind::StorageImage || slots[s].kind == layout::SlotKind::SampledTexture) {
                    Result<rhi::Ref<rhi::Texture>> image = makeTexture(device, contents.slots[s][e], slots[s], label);
                    if (!image.ok()) return image.error();
                    Status bound = slots[s].kind == layout::SlotKind::StorageImage
                                       ? (e == 0 ? block.value()->setStorageImage(s, image.value())
                                                 : makeError("arrays of storage images are not supported"))
                                       : block.value()->setTexture(s, image.value(), e);
                    if (!bound.ok()) return fail("binding '" + label + "'", bound.error());
                    created.images.push_back(image.value());
                    elements.push_back(nullptr);
                    continue;
                }
                if (slots[s].kind == layout::SlotKind::CombinedTextureSampler) {
                    // TextureSampler2D: the texture with Slang's harness's default sampler (linear filtering).
                    Result<rhi::Ref<rhi::Texture>> texture = makeTexture(device, contents.slots[s][e], slots[s], label);
                    if (!texture.ok()) return texture.error();
                    Result<rhi::Ref<rhi::Sampler>> sampler = device.createSampler(rhi::SamplerDesc{});
                    if (!sampler.ok()) return fail("sampler of '" + label + "'", sampler.error());
                    Status bound = block.value()->setCombined(s, texture.value(), sampler.value(), e);
                    if (!bound.ok()) return fail("binding '" + label + "'", bound.error());
                    created.images.push_back(texture.value());
                    created.samplers.push_back(sampler.value());
                    elements.push_back(nullptr);
                    continue;
                }
                if (slots[s].kind == layout::SlotKind::Sampler) {
                    Result<rhi::Ref<rhi::Sampler>> sampler = makeSampler(device, contents.slots[s][e], label);
                    if (!sampler.ok()) return fail("sampler '" + label + "'", sampler.error());
                    Status bound = block.value()->setSampler(s, sampler.value(), e);
                    if (!bound.ok()) return fail("binding '" + label + "'", bound.error());
                    created.samplers.push_back(sampler.value());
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
                                             const InputBinder& inputs, const std::string& label,
                                             const std::array<uint32_t, 3>& groups) {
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
    encoder->dispatch(groups[0], groups[1], groups[2]);  // groups of the entry point's [numthreads] size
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
        std::vector<uint32_t> words = wordsOf(bytes.value());
        // Only the words the directive gave are printed (the buffer may be padded to whole elements).
        const SlotContents& given = inputs.blocks()[out.block].slots[out.slot][out.element];
        if (given.givenWords > 0 && given.givenWords < words.size()) words.resize(given.givenWords);
        outputs.push_back({out.name, std::move(words), out.resource});
    }
    return outputs;
}

}  // namespace facet::run
