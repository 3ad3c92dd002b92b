// Uniform blocks and resources with their bindings: Vulkan `set`/`binding` from the block's descriptor set and
// slot bindings, GL binding points at the block's base of each class plus the slot's index, and on GL one
// combined sampler per layout CombinedPair the code samples through.
#include "GlslWriter.h"

namespace facet::compiler::targets {

namespace {

/// A struct without fields held by value inside `type` (through fields and arrays), or null.
const ir::Type* emptyStructInside(const ir::Module& module, const ir::Type* type, int depth = 0) {
    if (!type || depth > 64) return nullptr;
    if (type->kind == TypeKind::Array) return emptyStructInside(module, type->element, depth + 1);
    if (type->kind != TypeKind::Struct) return nullptr;
    const ir::StructDef* def = passes::structOf(module, type);
    if (!def) return nullptr;
    if (def->fields.empty()) return type;
    for (const ir::Field& f : def->fields)
        if (const ir::Type* inner = emptyStructInside(module, f.type, depth + 1)) return inner;
    return nullptr;
}

using layout::GlBindingClass;

struct GlobalIndex {
    const ir::Global* global = nullptr;
    const ir::Expr* index = nullptr;  // null: the whole global (not an array)
};

bool splitIndexed(const ir::Expr* e, GlobalIndex& out) {
    if (e->op == ExprOp::GlobalRef) {
        out = {e->global, nullptr};
        return true;
    }
    if (e->op == ExprOp::Index && e->operands[0]->op == ExprOp::GlobalRef) {
        out = {e->operands[0]->global, e->operands[1]};
        return true;
    }
    return false;
}

std::string lastSegment(const std::string& path) {
    size_t dot = path.rfind('.');
    return dot == std::string::npos ? path : path.substr(dot + 1);
}

}  // namespace

std::string GlslWriter::bindingDecls() {
    std::string out;
    auto findBlock = [&](const std::string& name) -> const layout::ProgramBlock* {
        const layout::ProgramBlock* b = m_bindings.findBlock(name);
        if (!b) internalError(SourceLoc{}, "the binding layout has no block '" + name + "'");
        return b;
    };
    auto where = [&](const layout::ProgramBlock& b, uint32_t vkBinding, GlBindingClass c, uint32_t glIndex) {
        if (vulkan()) return "set = " + std::to_string(b.vkSet) + ", binding = " + std::to_string(vkBinding);
        return "binding = " + std::to_string(b.glBaseOf(c) + glIndex);
    };
    auto live = [&](const ir::Global* g) {
        return std::find(m_module.globals.begin(), m_module.globals.end(), g) != m_module.globals.end();
    };

    // Loose uniforms: one std140 block whose member offsets are the layout's (only the used ones are here).
    std::vector<std::pair<uint32_t, std::string>> looseMembers;  // by offset: GLSL wants them in order
    const layout::ProgramBlock* globals = nullptr;
    for (const ir::Global* g : m_module.globals) {
        if (g->kind != ir::GlobalKind::Uniform || m_interface.find(g) || m_resources.findResource(g) ||
            m_resources.findUniformBlock(g))
            continue;
        SourceLoc at = g->decl ? g->decl->span.begin : SourceLoc{};
        if (m_datalessLoose.count(g)) {
            out += "\n" + typeName(g->type, at) + " " + globalName(g) + ";  // no data: nothing to bind\n";
            continue;
        }
        if (!globals && !(globals = findBlock(layout::kLooseBlockName))) return out;
        const layout::UniformField* field = globals->layout.findField(g->name);
        if (!field) {
            internalError(at, "the loose uniform '" + g->name + "' has no offset in the layout");
            continue;
        }
        looseMembers.push_back({field->offset, "    layout(offset = " + std::to_string(field->offset) +
                                                   (g->columnMajor ? ", row_major" : "") + ") " +
                                                   typeName(g->type, at) + " " + m_looseMemberNames[g] + ";\n"});
    }
    std::sort(looseMembers.begin(), looseMembers.end());
    std::string loose;
    for (const auto& member : looseMembers) loose += member.second;
    if (!loose.empty())
        out += "\nlayout(std140, " +
               where(*globals, globals->layout.uniformVkBinding, GlBindingClass::UniformBuffer, 0) + ") uniform " +
               m_names.unique(std::string("Globals_") + shaderStageName(m_stage)) + " {\n" + loose + "} " +
               m_looseInstance + ";\n";

    // cbuffers: uniform-buffer slots of the loose block, members at their own offsets.
    for (const ir::UniformGroup* group : m_module.groups) {
        const layout::ProgramBlock* b = findBlock(layout::kLooseBlockName);
        if (!b) return out;
        SourceLoc at = group->decl ? group->decl->span.begin : SourceLoc{};
        const layout::SlotLayout* slot = b->layout.findSlot(group->name);
        if (!slot || slot->kind != layout::SlotKind::UniformBuffer || slot->resource.element.empty()) {
            internalError(at, "the cbuffer '" + group->name + "' has no uniform-buffer slot in the layout");
            continue;
        }
        out += "\nlayout(std140, " + where(*b, slot->vkBinding, GlBindingClass::UniformBuffer, slot->glIndex) +
               ") uniform " + m_names.unique(group->name) + " {\n";
        for (const ir::Global* m : group->members) {
            const layout::TypeLayout* f = slot->resource.element[0].findField(m->name);
            if (!f) internalError(at, "cbuffer member '" + m->name + "' has no offset");
            out += "    layout(offset = " + std::to_string(f ? f->offset : 0) + (m->columnMajor ? ", row_major" : "") +
                   ") " + typeName(m->type, at) + " " + globalName(m) + ";\n";
        }
        out += "};\n";
    }

    // The plain data of parameter blocks and ConstantBuffers: a block holding one member of the data type.
    for (const passes::UniformBlockGlobal& u : m_resources.uniformBlocks) {
        if (!live(u.global)) continue;
        const layout::ProgramBlock* b = findBlock(u.block);
        if (!b) continue;
        uint32_t vk = b->layout.uniformVkBinding, gl = 0;
        if (!u.slot.empty()) {
            const layout::SlotLayout* slot = b->layout.findSlot(u.slot);
            if (!slot || slot->kind != layout::SlotKind::UniformBuffer) {
                internalError(SourceLoc{}, "'" + u.slot + "' is no uniform-buffer slot of block '" + u.block + "'");
                continue;
            }
            vk = slot->vkBinding;
            gl = slot->glIndex;
        } else if (b->layout.uniformSize == 0) {
            internalError(SourceLoc{}, "block '" + u.block + "' has no uniform data in the layout");
        }
        // GLSL has no empty structs: one stands in with a placeholder member, which would take bytes in a
        // block where the layout gives it none. Refused rather than laid out differently from reflection.
        if (const ir::Type* empty = emptyStructInside(m_module, u.global->type)) {
            unsupported(u.global->decl ? u.global->decl->span.begin : SourceLoc{},
                        "a struct without data (" + ast::typeName(empty) + ") inside the uniform data of '" + u.block +
                            "'");
            continue;
        }
        out += "\nlayout(std140, " + where(*b, vk, GlBindingClass::UniformBuffer, gl) + ") uniform " +
               m_names.unique(globalName(u.global) + "_Block") + " {\n    " + typeName(u.global->type, SourceLoc{}) +
               " " + globalName(u.global) + ";\n};\n";
    }

    // Resources.
    for (const passes::ResourceGlobal& r : m_resources.resources) {
        if (!live(r.global)) continue;
        const layout::ProgramBlock* b = findBlock(r.block);
        if (!b) continue;
        SourceLoc at = r.global->decl ? r.global->decl->span.begin : SourceLoc{};
        const ir::Type* elementType = r.global->type->kind == TypeKind::Array ? r.global->type->element : r.global->type;
        if (elementType->kind == TypeKind::Resource &&
            elementType->resource == ast::ResourceKind::RaytracingAccelerationStructure) {
            rayTracingUnavailable(at, "RaytracingAccelerationStructure");  // it has no binding (TypeLayout.cpp)
            continue;
        }
        const layout::SlotLayout* slot = b->layout.findSlot(r.slot);
        if (!slot) {
            internalError(at, "block '" + r.block + "' has no slot '" + r.slot + "'");
            continue;
        }
        const ir::Type* type = r.global->type;
        std::string count;
        if (type->kind == TypeKind::Array) {
            count = "[" + std::to_string(type->count.value) + "]";
            type = type->element;
        }
        const std::string name = globalName(r.global);
        switch (slot->kind) {
            case layout::SlotKind::SampledTexture:
            case layout::SlotKind::Sampler:
                if (vulkan())
                    out += "layout(" + where(*b, slot->vkBinding, GlBindingClass::TextureUnit, 0) + ") uniform " +
                           typeName(type, at) + " " + name + count + ";\n";
                break;  // GL: combined samplers, declared where they are first used
            case layout::SlotKind::CombinedTextureSampler:
                // Sampler2D: one GLSL sampler2D on both targets (Vulkan's binding, GL's texture unit).
                out += "layout(" + where(*b, slot->vkBinding, GlBindingClass::TextureUnit, slot->glIndex) +
                       ") uniform " + typeName(type, at) + " " + name + count + ";\n";
                break;
            case layout::SlotKind::StorageBuffer: {
                const bool bytes = type->resource == ast::ResourceKind::ByteAddressBuffer ||
                                   type->resource == ast::ResourceKind::RWByteAddressBuffer;
                if (!bytes && type->resource != ast::ResourceKind::StructuredBuffer &&
                    type->resource != ast::ResourceKind::RWStructuredBuffer) {
                    unsupported(at, "the buffer type " + ast::typeName(type));
                    break;
                }
                const std::string element = bytes ? "uint" : typeName(type->element, at);
                out += "layout(std430, " + where(*b, slot->vkBinding, GlBindingClass::StorageBuffer, slot->glIndex) +
                       ") " + (slot->writable ? "" : "readonly ") + "buffer " + m_names.unique(name + "_Buffer") +
                       " {\n    " + element + " data[];\n} " + name + count + ";\n";
                break;
            }
            case layout::SlotKind::UniformTexelBuffer:
            case layout::SlotKind::StorageTexelBuffer: {
                // Buffer<T> / RWBuffer<T>: texels of T's format (the RHI binds the buffer in that format).
                const bool rw = slot->kind == layout::SlotKind::StorageTexelBuffer;
                const ir::Type* element = type->element;
                const ScalarKind scalar = element ? element->scalar : ScalarKind::Float;
                const char* prefix = scalar == ScalarKind::Int ? "i" : scalar == ScalarKind::UInt ? "u" : "";
                if (scalar != ScalarKind::Int && scalar != ScalarKind::UInt && scalar != ScalarKind::Float) {
                    unsupported(at, "typed buffers of " + ast::typeName(element) + " (32-bit elements only)");
                    break;
                }
                out += "layout(" +
                       where(*b, slot->vkBinding, rw ? GlBindingClass::ImageUnit : GlBindingClass::TextureUnit,
                             slot->glIndex) +
                       (rw ? ", " + imageFormat(type, at) : std::string()) + ") uniform " + prefix +
                       (rw ? "imageBuffer " : "samplerBuffer ") + name + count + ";\n";
                break;
            }
            case layout::SlotKind::StorageImage:
                out += "layout(" + where(*b, slot->vkBinding, GlBindingClass::ImageUnit, slot->glIndex) + ", " +
                       imageFormat(type, at) + ") uniform " + textureTypeName(type, "image", false, at) + " " + name +
                       count + ";\n";
                break;
            default:
                unsupported(at, "resources of slot kind " + std::string(layout::slotKindName(slot->kind)));
        }
    }
    return out;
}

std::string GlslWriter::combinedSampler(const ir::Expr* texture, const ir::Expr* sampler, bool shadow, SourceLoc at) {
    GlobalIndex tex, samp;
    if (!splitIndexed(texture, tex) || (sampler && !splitIndexed(sampler, samp)))
        return unsupported(at, "this texture or sampler expression on OpenGL");
    const passes::ResourceGlobal* rt = m_resources.findResource(tex.global);
    const passes::ResourceGlobal* rs = sampler ? m_resources.findResource(samp.global) : nullptr;
    if (!rt || (sampler && !rs)) return internalError(at, "a texture or sampler that is not a resource global");
    if (rs && rs->block != rt->block)
        return unsupported(at, "sampling a texture with a sampler of another parameter block on OpenGL");
    const layout::ProgramBlock* block = m_bindings.findBlock(rt->block);
    if (!block) return internalError(at, "no block '" + rt->block + "' in the layout");
    uint32_t ts = 0, ss = layout::CombinedPair::kNoSampler;
    const layout::SlotLayout* texSlot = block->layout.findSlot(rt->slot, &ts);
    if (!texSlot || (rs && !block->layout.findSlot(rs->slot, &ss)))
        return internalError(at, "texture or sampler slot missing");

    auto constIndex = [](const ir::Expr* index, int64_t& value) {
        if (!index) return value = 0, true;
        if (index->op == ExprOp::ConstInt) return value = index->intValue, true;
        return false;
    };
    // The unit of (texture element, sampler element); without a sampler, any unit of the texture element works
    // for texelFetch and textureSize, the one without a sampler first.
    auto unitOf = [&](uint32_t te, uint32_t se, uint32_t& unit) {
        const layout::CombinedPair* any = nullptr;
        for (const layout::CombinedPair& p : block->layout.combinedPairs) {
            if (p.textureSlot != ts || p.textureElement != te) continue;
            if (sampler ? (p.samplerSlot == ss && p.samplerElement == se)
                        : p.samplerSlot == layout::CombinedPair::kNoSampler) {
                unit = p.glUnit;
                return true;
            }
            if (!sampler && !any) any = &p;
        }
        if (any) unit = any->glUnit;
        return any != nullptr;
    };
    int64_t texConst = 0, sampConst = 0;
    const bool texFixed = constIndex(tex.index, texConst), sampFixed = constIndex(samp.index, sampConst);
    std::string samplerName = rs ? "_" + lastSegment(rs->slot) : std::string("_fetch");  // fetch-only: no sampler state
    uint32_t first = 0, count = 1;
    std::string indexText, key;
    // A texture array sampled through one sampler (or a sampler array with the same index) is one combined
    // array when its pairs are consecutive units; a constant index uses that array too when it exists.
    auto arrayUnits = [&]() {
        if (texSlot->count < 2 || (!sampFixed && !(samp.index && expr(samp.index) == expr(tex.index)))) return false;
        for (uint32_t k = 0; k < texSlot->count; ++k) {
            uint32_t unit = 0;
            if (!unitOf(k, sampFixed ? uint32_t(sampConst) : k, unit) || (k > 0 && unit != first + k)) return false;
            if (k == 0) first = unit;
        }
        return true;
    };
    if (arrayUnits()) {
        count = texSlot->count;
        key = std::to_string(ts) + ":*:" + std::to_string(ss) + ":" + (sampFixed ? std::to_string(sampConst) : "*");
        indexText = "[" + (texFixed ? std::to_string(texConst) : expr(tex.index)) + "]";
    } else if (texFixed && sampFixed) {
        if (!unitOf(uint32_t(texConst), uint32_t(sampConst), first))
            return unsupported(at,
                               "this texture-sampler combination on OpenGL: the layout has no combined pair for it");
        key = std::to_string(ts) + ":" + std::to_string(texConst) + ":" + std::to_string(ss) + ":" +
              std::to_string(sampConst);
        if (tex.index) samplerName += std::to_string(texConst);
    } else if (!texFixed && (sampFixed || (samp.index && expr(samp.index) == expr(tex.index)))) {
        return unsupported(
            at, "this texture-sampler combination on OpenGL: its combined pairs are not consecutive texture units");
    } else {
        return unsupported(at, "sampling through a run-time sampler index that differs from the texture's on OpenGL");
    }
    key = rt->block + ":" + key + (shadow ? ":shadow" : "");
    auto it = m_combinedNames.find(key);
    if (it == m_combinedNames.end()) {
        const ir::Type* texType =
            tex.global->type->kind == TypeKind::Array ? tex.global->type->element : tex.global->type;
        const std::string name = m_names.unique(globalName(tex.global) + samplerName);
        m_combinedDecls.push_back(
            "layout(binding = " + std::to_string(block->glBaseOf(layout::GlBindingClass::TextureUnit) + first) +
            ") uniform " + textureTypeName(texType, "sampler", shadow, at) + " " + name +
            (count > 1 ? "[" + std::to_string(count) + "]" : std::string()) + ";\n");
        it = m_combinedNames.emplace(key, name).first;
    }
    return it->second + indexText;
}

}  // namespace facet::compiler::targets
