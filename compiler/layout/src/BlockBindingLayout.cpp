// A block's binding layout from its std140 type layout: the plain data flattened by path, then the resource
// slots depth first, then the bindings by the rule of docs/parameter-blocks.md (Vulkan: uniform data at binding
// 0, reserved even when absent, slots at 1, 2, ...; GL: per class, uniform data first in the UBO range).
#include "facet/compiler/layout/BlockBindingLayout.h"

namespace facet::compiler::layout {

namespace {

// A cursor needs every field by path, but a huge array of structs would make millions of entries: past this
// the block is refused with a message rather than silently truncated.
constexpr size_t kMaxUniformFields = 1u << 16;

std::string join(const std::string& path, const std::string& name) { return path.empty() ? name : path + "." + name; }

class BlockWalker {
public:
    BlockWalker(BlockBindingLayout& block, TypeLayoutBuilder& builder, const TextureSamplerUses& uses)
        : m_block(block), m_builder(builder), m_uses(uses) {}

    Status run() {
        const TypeLayout& data = m_block.data;
        if (data.hasData) {
            if (data.kind == LayoutKind::Struct) {
                FACET_TRY(dataFields(data, "", 0));
            } else {
                FACET_TRY(dataNode(data, "", 0));
            }
        }
        // A struct root records itself as it is walked; loose parameters (no type) are the owner-less root.
        if (data.kind != LayoutKind::Struct || data.type == nullptr) m_where.push_back({m_block.type, "", 1});
        FACET_TRY(slots(data, "", 1));
        return Status::success();
    }
    std::vector<detail::Occurrence>& occurrences() { return m_where; }

private:
    Status dataFields(const TypeLayout& s, const std::string& path, uint32_t base) {
        for (const TypeLayout& f : s.fields)
            if (f.hasData) FACET_TRY(dataNode(f, join(path, f.name), base + f.offset));
        return Status::success();
    }

    Status dataNode(const TypeLayout& node, const std::string& path, uint32_t offset) {
        if (m_block.uniformFields.size() >= kMaxUniformFields)
            return makeError("block '" + m_block.name + "' has more than " + std::to_string(kMaxUniformFields) +
                             " uniform fields");
        if (node.unsized)
            return makeError("field '" + path + "' of block '" + m_block.name +
                             "' is an unsized array: only a storage buffer may end in one");
        UniformField f;
        f.path = path;
        f.offset = offset;
        f.size = node.size;
        f.type = node.type;
        f.kind = node.kind;
        f.arrayCount = node.arrayCount;
        f.arrayStride = node.arrayStride;
        f.matrixStride = node.matrixStride;
        f.matrixLayout = node.matrixLayout;
        m_block.uniformFields.push_back(f);
        if (node.kind == LayoutKind::Struct) return dataFields(node, path, offset);
        if (node.kind == LayoutKind::Array)
            for (uint32_t i = 0; i < node.arrayCount; ++i)
                FACET_TRY(
                    dataNode(node.element[0], path + "[" + std::to_string(i) + "]", offset + i * node.arrayStride));
        return Status::success();
    }

    Status slots(const TypeLayout& node, const std::string& path, uint32_t instances) {
        switch (node.kind) {
            case LayoutKind::Struct:
                if (node.type) m_where.push_back({node.type, path, instances});
                for (const TypeLayout& f : node.fields)
                    if (f.hasResources) FACET_TRY(slots(f, join(path, f.name), instances));
                return Status::success();
            case LayoutKind::Array:
                if (node.unsized)
                    return makeError("'" + path + "' in block '" + m_block.name +
                                     "': unsized arrays of resources are not supported");
                return slots(node.element[0], path, instances * node.arrayCount);
            case LayoutKind::Resource:
                return addSlot(node, path, instances);
            case LayoutKind::ConstantBuffer:
                // A ConstantBuffer<T> whose T holds resources (Slang): the buffer of T's data, then T's
                // resources as slots of the enclosing block, named by their path (`cb.texture`), in order.
                FACET_TRY(addSlot(node, path, instances));
                if (node.element[0].hasResources) {
                    if (instances != 1)
                        return makeError("'" + path + "' in block '" + m_block.name +
                                         "': arrays of ConstantBuffer whose element holds resources are not supported");
                    return slots(node.element[0], path, instances);
                }
                return Status::success();
            case LayoutKind::ParameterBlock: {
                if (instances != 1)
                    return makeError("'" + path + "' in block '" + m_block.name +
                                     "': arrays of ParameterBlock are not supported");
                Result<BlockBindingLayout> child = layoutBlockFromData(
                    typeName(node.element[0].type), node.element[0].type, node.element[0], m_builder, m_uses);
                if (!child)
                    return makeError("nested block '" + path + "' of '" + m_block.name + "': " + child.error().message);
                child->pathInParent = path;
                m_block.children.push_back(std::move(child.value()));
                return Status::success();
            }
            default:
                return Status::success();
        }
    }

    Status addSlot(const TypeLayout& node, const std::string& path, uint32_t count) {
        SlotLayout slot;
        slot.name = path;
        slot.count = count;
        slot.textureShape = node.textureShape;
        slot.writable = node.writable;
        slot.comparison = node.comparison;
        slot.resource = node;
        if (node.kind == LayoutKind::ConstantBuffer) {
            slot.kind = SlotKind::UniformBuffer;
        } else {
            switch (node.resourceClass) {
                case ResourceClass::SampledTexture:
                    slot.kind = SlotKind::SampledTexture;
                    break;
                case ResourceClass::Sampler:
                    slot.kind = SlotKind::Sampler;
                    break;
                case ResourceClass::StorageBuffer:
                    slot.kind = SlotKind::StorageBuffer;
                    break;
                case ResourceClass::StorageImage:
                    slot.kind = SlotKind::StorageImage;
                    break;
                case ResourceClass::CombinedTextureSampler:
                    slot.kind = SlotKind::CombinedTextureSampler;
                    break;
                case ResourceClass::TexelBuffer:
                    slot.kind = node.writable ? SlotKind::StorageTexelBuffer : SlotKind::UniformTexelBuffer;
                    break;
                case ResourceClass::None:
                    return makeError("'" + path + "' has no resource class");
            }
        }
        m_block.slots.push_back(std::move(slot));
        return Status::success();
    }

    BlockBindingLayout& m_block;
    TypeLayoutBuilder& m_builder;
    const TextureSamplerUses& m_uses;
    std::vector<detail::Occurrence> m_where;
};

// The default mapping rule, the same as rhi::BlockLayoutBuilder's.
void assignBindings(BlockBindingLayout& block) {
    uint32_t vk = block.uniformVkBinding + 1;
    uint32_t next[kGlBindingClassCount] = {};
    if (block.uniformSize > 0) next[size_t(GlBindingClass::UniformBuffer)] = 1;
    for (SlotLayout& slot : block.slots) {
        slot.vkBinding = vk++;
        GlBindingClass c;
        switch (slot.kind) {
            case SlotKind::UniformBuffer:
                c = GlBindingClass::UniformBuffer;
                break;
            case SlotKind::StorageBuffer:
                c = GlBindingClass::StorageBuffer;
                break;
            case SlotKind::StorageImage:
                c = GlBindingClass::ImageUnit;
                break;
            case SlotKind::CombinedTextureSampler:
            case SlotKind::UniformTexelBuffer:
                c = GlBindingClass::TextureUnit;
                break;
            case SlotKind::StorageTexelBuffer:
                c = GlBindingClass::ImageUnit;
                break;
            default:
                continue;  // separate textures and samplers reach GL through combined pairs
        }
        slot.glIndex = next[size_t(c)];
        next[size_t(c)] += slot.count;
    }
    for (size_t c = 0; c < kGlBindingClassCount; ++c) block.glRange[c] = next[c];
}

}  // namespace

const char* slotKindName(SlotKind kind) {
    switch (kind) {
        case SlotKind::SampledTexture:
            return "SampledTexture";
        case SlotKind::Sampler:
            return "Sampler";
        case SlotKind::CombinedTextureSampler:
            return "CombinedTextureSampler";
        case SlotKind::UniformBuffer:
            return "UniformBuffer";
        case SlotKind::StorageBuffer:
            return "StorageBuffer";
        case SlotKind::StorageImage:
            return "StorageImage";
        case SlotKind::UniformTexelBuffer:
            return "UniformTexelBuffer";
        case SlotKind::StorageTexelBuffer:
            return "StorageTexelBuffer";
    }
    return "?";
}

const SlotLayout* BlockBindingLayout::findSlot(std::string_view slotName, uint32_t* index) const {
    for (uint32_t i = 0; i < slots.size(); ++i)
        if (slots[i].name == slotName) {
            if (index) *index = i;
            return &slots[i];
        }
    return nullptr;
}

const UniformField* BlockBindingLayout::findField(std::string_view path) const {
    for (const UniformField& f : uniformFields)
        if (f.path == path) return &f;
    return nullptr;
}

Result<BlockBindingLayout> layoutBlockFromData(std::string name, ast::Type* type, TypeLayout data,
                                               TypeLayoutBuilder& builder, const TextureSamplerUses& uses) {
    BlockBindingLayout block;
    block.name = std::move(name);
    block.type = type;
    block.data = std::move(data);
    block.uniformSize = block.data.hasData ? block.data.size : 0;
    BlockWalker walker(block, builder, uses);
    FACET_TRY(walker.run());
    assignBindings(block);
    // Combined pairs take texture units after the Sampler2D (combined texture-sampler) slots.
    Result<std::vector<CombinedPair>> pairs = detail::combinePairs(block, walker.occurrences(), uses);
    if (!pairs) return makeError("block '" + block.name + "': " + pairs.error().message);
    block.combinedPairs = std::move(pairs.value());
    uint32_t& units = block.glRange[size_t(GlBindingClass::TextureUnit)];
    for (CombinedPair& p : block.combinedPairs) p.glUnit = units++;
    return block;
}

Result<BlockBindingLayout> layoutParameterBlock(ast::Type* type, TypeLayoutBuilder& builder,
                                                const TextureSamplerUses& uses) {
    if (type && type->kind == ast::TypeKind::Resource && type->resource == ast::ResourceKind::ParameterBlock)
        type = type->element;
    Result<TypeLayout> data = builder.layoutOf(type, LayoutRules::std140());
    if (!data)
        return makeError("ParameterBlock<" + (type ? ast::typeName(type) : std::string("?")) +
                         ">: " + data.error().message);
    return layoutBlockFromData(ast::typeName(type), type, std::move(data.value()), builder, uses);
}

}  // namespace facet::compiler::layout
