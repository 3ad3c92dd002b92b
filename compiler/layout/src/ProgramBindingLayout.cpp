// A program's blocks in order and their places: Vulkan set = block index; GL ranges laid end to end per class.
#include "facet/compiler/layout/ProgramBindingLayout.h"

namespace facet::compiler::layout {

using namespace ast;

namespace {

bool isParameterBlock(const ShaderParameter& p) {
    return !p.isCBuffer && p.type && p.type->kind == TypeKind::Resource &&
           p.type->resource == ResourceKind::ParameterBlock;
}

// The loose parameters as one block: their plain data is one std140 struct in declaration order, and each
// cbuffer is a uniform-buffer slot of that block, in its place among the other resources.
Result<BlockBindingLayout> layoutLoose(const std::vector<const ShaderParameter*>& loose, TypeLayoutBuilder& builder,
                                       const TextureSamplerUses& uses) {
    std::vector<FieldInfo> dataFields;
    for (const ShaderParameter* p : loose) {
        if (p->isCBuffer) continue;
        if (p->type == nullptr) return makeError("parameter '" + p->name + "' has no type (was its module checked?)");
        dataFields.push_back({p->name, nullptr, p->type, p->modifiers});
    }
    Result<TypeLayout> root = builder.layoutOfFields(dataFields, LayoutRules::std140(), kLooseBlockName);
    if (!root) return makeError(std::string(kLooseBlockName) + ": " + root.error().message);
    // cbuffers hold no data of the enclosing block, so putting them among the fields moves no offset.
    std::vector<TypeLayout> fields;
    size_t next = 0;
    for (const ShaderParameter* p : loose) {
        if (!p->isCBuffer) {
            fields.push_back(std::move(root->fields[next++]));
            continue;
        }
        Result<TypeLayout> members = builder.layoutOfFields(p->cbufferFields, LayoutRules::std140(), p->name);
        if (!members) return makeError("cbuffer '" + p->name + "': " + members.error().message);
        if (members->hasResources)
            return makeError("cbuffer '" + p->name + "' holds resources, which is not supported: declare them outside it");
        TypeLayout cb;
        cb.name = p->name;
        cb.kind = LayoutKind::ConstantBuffer;
        cb.hasResources = true;
        cb.element.push_back(std::move(members.value()));
        fields.push_back(std::move(cb));
        root->hasResources = true;
    }
    root->fields = std::move(fields);
    return layoutBlockFromData(kLooseBlockName, nullptr, std::move(root.value()), builder, uses);
}

}  // namespace

const ProgramBlock* ProgramBindingLayout::findBlock(std::string_view parameterName) const {
    for (const ProgramBlock& b : blocks)
        if (b.parameterName == parameterName) return &b;
    return nullptr;
}

Result<ProgramBindingLayout> layoutProgram(const std::vector<ShaderParameter>& globals,
                                           const std::vector<ShaderParameter>& entryParams, TypeLayoutBuilder& builder,
                                           const TextureSamplerUses& uses) {
    std::vector<const ShaderParameter*> loose, tops;
    for (const auto* list : {&globals, &entryParams}) {
        // An interface-typed parameter's concrete data is "pending" (Slang's layout of existential
        // parameters): after the ordinary data of its scope (the globals, then the entry parameters).
        std::vector<const ShaderParameter*> pending;
        for (const ShaderParameter& p : *list) {
            if (isParameterBlock(p)) tops.push_back(&p);
            else (p.pendingData ? pending : loose).push_back(&p);
        }
        loose.insert(loose.end(), pending.begin(), pending.end());
    }

    ProgramBindingLayout program;
    if (!loose.empty()) {
        Result<BlockBindingLayout> block = layoutLoose(loose, builder, uses);
        if (!block) return block.error();
        ProgramBlock pb;
        pb.parameterName = kLooseBlockName;
        pb.layout = std::move(block.value());
        pb.loose = true;
        for (const ShaderParameter* p : loose) pb.fieldEntryPoints.push_back(p->entryPoint);
        program.blocks.push_back(std::move(pb));
    }
    for (const ShaderParameter* p : tops) {
        Result<BlockBindingLayout> block = layoutParameterBlock(p->type, builder, uses);
        if (!block) return makeError("parameter '" + p->name + "': " + block.error().message);
        ProgramBlock pb;
        pb.parameterName = p->name;
        pb.layout = std::move(block.value());
        pb.entryPoint = p->entryPoint;
        program.blocks.push_back(std::move(pb));
    }
    // Sub-blocks after every top-level block, breadth first: each block's children in declaration order.
    for (size_t i = 0; i < program.blocks.size(); ++i) {
        std::vector<BlockBindingLayout> children = program.blocks[i].layout.children;
        for (BlockBindingLayout& child : children) {
            ProgramBlock pb;
            pb.parameterName = program.blocks[i].parameterName + "." + child.pathInParent;
            pb.layout = std::move(child);
            pb.parent = int(i);
            program.blocks.push_back(std::move(pb));
        }
    }
    uint32_t next[kGlBindingClassCount] = {};
    for (size_t i = 0; i < program.blocks.size(); ++i) {
        ProgramBlock& b = program.blocks[i];
        b.vkSet = uint32_t(i);
        for (size_t c = 0; c < kGlBindingClassCount; ++c) {
            b.glBase[c] = next[c];
            next[c] += b.layout.glRange[c];
        }
    }
    for (size_t c = 0; c < kGlBindingClassCount; ++c) program.glTotal[c] = next[c];
    return program;
}

}  // namespace facet::compiler::layout
