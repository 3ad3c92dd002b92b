// The reflection JSON of a compiled program (docs/reflection-json.md): one document with Facet's shape (blocks,
// slots, GL ranges, types) and slangc's (parameters with bindings; SlangShapeJson.cpp), whose top-level keys do
// not collide: both list "entryPoints", and Facet's entries are a subset of slangc's. Everything comes from the
// program's binding layout and kernels: what the RHI consumes is exactly what is printed.
#include "facet/compiler/ReflectionJson.h"

#include <set>

#include "ReflectionJsonParts.h"
#include "facet/compiler/layout/TypeLayout.h"

namespace facet::compiler {

namespace reflection {

const char* glClassKey(layout::GlBindingClass c) {
    switch (c) {
        case layout::GlBindingClass::UniformBuffer: return "uniformBuffer";
        case layout::GlBindingClass::TextureUnit: return "textureUnit";
        case layout::GlBindingClass::StorageBuffer: return "storageBuffer";
        case layout::GlBindingClass::ImageUnit: return "imageUnit";
        default: return "?";
    }
}

void writeGlBases(JsonWriter& json, std::string_view key, const uint32_t* values) {
    json.beginObject(key);
    for (size_t c = 0; c < layout::kGlBindingClassCount; ++c)
        json.field(glClassKey(layout::GlBindingClass(c)), values[c]);
    json.endObject();
}

}  // namespace reflection

namespace {

using reflection::glClassKey;
using reflection::writeGlBases;

const char* matrixLayoutName(layout::MatrixLayout m) {
    return m == layout::MatrixLayout::RowMajor ? "row_major" : "column_major";
}

/// The GL binding class a slot's index counts in (textures and samplers bind through combined pairs).
bool glClassOf(layout::SlotKind kind, layout::GlBindingClass& out) {
    switch (kind) {
        case layout::SlotKind::UniformBuffer: out = layout::GlBindingClass::UniformBuffer; return true;
        case layout::SlotKind::StorageBuffer: out = layout::GlBindingClass::StorageBuffer; return true;
        case layout::SlotKind::StorageImage: out = layout::GlBindingClass::ImageUnit; return true;
        case layout::SlotKind::CombinedTextureSampler: out = layout::GlBindingClass::TextureUnit; return true;
        case layout::SlotKind::UniformTexelBuffer: out = layout::GlBindingClass::TextureUnit; return true;
        case layout::SlotKind::StorageTexelBuffer: out = layout::GlBindingClass::ImageUnit; return true;
        default: return false;
    }
}

std::string typeText(const ast::Type* type) { return type ? ast::typeName(type) : ""; }

void writeBlock(JsonWriter& json, const layout::ProgramBlock& block, const layout::ProgramBindingLayout& program) {
    const layout::BlockBindingLayout& b = block.layout;
    json.beginObject();
    json.field("name", block.parameterName);
    json.field("type", b.type ? typeText(b.type) : b.name);
    json.field("loose", block.loose);
    if (block.parent >= 0) json.field("parent", program.blocks[size_t(block.parent)].parameterName);
    json.beginObject("vulkan");
    json.field("set", block.vkSet);
    json.endObject();
    json.beginObject("opengl");
    writeGlBases(json, "base", block.glBase);
    writeGlBases(json, "count", b.glRange);
    json.endObject();
    json.beginObject("uniform");
    json.field("size", b.uniformSize);
    if (b.uniformSize) {
        json.field("vulkanBinding", b.uniformVkBinding);
        json.field("openglBinding", block.glBaseOf(layout::GlBindingClass::UniformBuffer));
    }
    json.beginArray("fields");
    for (const layout::UniformField& f : b.uniformFields) {
        json.beginObject();
        json.field("path", f.path);
        json.field("type", typeText(f.type));
        json.field("kind", layout::layoutKindName(f.kind));
        json.field("offset", f.offset);
        json.field("size", f.size);
        if (f.kind == layout::LayoutKind::Array) {
            json.field("count", f.arrayCount);
            json.field("stride", f.arrayStride);
        }
        if (f.kind == layout::LayoutKind::Matrix) {
            json.field("matrixStride", f.matrixStride);
            json.field("matrixLayout", matrixLayoutName(f.matrixLayout));
        }
        json.endObject();
    }
    json.endArray();
    json.endObject();
    json.beginArray("slots");
    for (const layout::SlotLayout& s : b.slots) {
        json.beginObject();
        json.field("name", s.name);
        json.field("kind", layout::slotKindName(s.kind));
        json.field("count", s.count);
        if (s.textureShape != layout::TextureShape::None) json.field("shape", layout::textureShapeName(s.textureShape));
        if (s.writable) json.field("writable", true);
        if (s.comparison) json.field("comparison", true);
        json.field("vulkanBinding", s.vkBinding);
        layout::GlBindingClass glClass;
        if (glClassOf(s.kind, glClass)) {
            json.field("openglClass", glClassKey(glClass));
            json.field("openglBinding", block.glBaseOf(glClass) + s.glIndex);
        }
        if (s.kind == layout::SlotKind::StorageBuffer && !s.resource.element.empty()) {
            json.field("elementType", typeText(s.resource.element[0].type));
            json.field("elementStride", s.resource.element[0].size);
        }
        json.endObject();
    }
    json.endArray();
    json.beginArray("combinedSamplers");
    for (const layout::CombinedPair& p : b.combinedPairs) {
        json.beginObject();
        json.field("texture", b.slots[p.textureSlot].name);
        json.field("textureElement", p.textureElement);
        if (p.samplerSlot != layout::CombinedPair::kNoSampler) {
            json.field("sampler", b.slots[p.samplerSlot].name);
            json.field("samplerElement", p.samplerElement);
        }
        json.field("openglUnit", block.glBaseOf(layout::GlBindingClass::TextureUnit) + p.glUnit);
        json.endObject();
    }
    json.endArray();
    json.endObject();
}

/// Every struct type of the blocks' uniform data, once, with its std140 fields.
void collectStructs(const layout::TypeLayout& node, std::set<std::string>& seen,
                    std::vector<const layout::TypeLayout*>& out) {
    if (node.kind == layout::LayoutKind::Struct && node.type) {
        std::string name = typeText(node.type);
        if (seen.insert(name).second) out.push_back(&node);
    }
    for (const layout::TypeLayout& f : node.fields) collectStructs(f, seen, out);
    for (const layout::TypeLayout& e : node.element) collectStructs(e, seen, out);
}

void writeStruct(JsonWriter& json, const layout::TypeLayout& s) {
    json.beginObject();
    json.field("name", typeText(s.type));
    json.field("size", s.size);
    json.field("alignment", s.alignment);
    json.beginArray("fields");
    for (const layout::TypeLayout& f : s.fields) {
        json.beginObject();
        json.field("name", f.name);
        json.field("type", typeText(f.type));
        if (f.hasData) {
            json.field("offset", f.offset);
            json.field("size", f.size);
        } else {
            json.field("binding", true);  // a resource: a slot of the block, no bytes
        }
        json.endObject();
    }
    json.endArray();
    json.endObject();
}

}  // namespace

std::string reflectionJson(const CompiledProgram& program, const std::string& source) {
    JsonWriter json;
    json.beginObject();
    json.field("format", kReflectionJsonFormat);
    json.field("version", kReflectionJsonVersion);
    json.field("source", source);
    json.field("target", targetName(program.target));
    reflection::writeSlangParameters(json, program, -1, true);
    json.beginArray("entryPoints");
    for (size_t e = 0; e < program.kernels.size(); ++e) {
        const Kernel& k = program.kernels[e];
        json.beginObject();
        json.field("name", k.entryName);
        json.field("stage", shaderStageName(k.stage));
        reflection::writeSlangParameters(json, program, int(e), false);
        if (k.stage == Stage::Compute)
            json.numbers("threadGroupSize", {k.numThreads[0], k.numThreads[1], k.numThreads[2]});
        json.endObject();
    }
    json.endArray();
    json.beginArray("blocks");
    for (const layout::ProgramBlock& block : program.bindings.blocks) writeBlock(json, block, program.bindings);
    json.endArray();
    writeGlBases(json, "openglTotals", program.bindings.glTotal);
    std::set<std::string> seen;
    std::vector<const layout::TypeLayout*> structs;
    for (const layout::ProgramBlock& block : program.bindings.blocks) collectStructs(block.layout.data, seen, structs);
    json.beginArray("types");
    for (const layout::TypeLayout* s : structs) writeStruct(json, *s);
    json.endArray();
    if (!program.specializationParams.empty()) {
        // The program's interface-typed parameters and type_params, in the order of its specialization
        // arguments, with the type each was specialized to ("argument", absent when unspecialized).
        json.beginArray("specializationParameters");
        for (size_t i = 0; i < program.specializationParams.size(); ++i) {
            const SpecializationParamInfo& p = program.specializationParams[i];
            json.beginObject({}, true);
            json.field("index", int64_t(i));
            json.field("name", p.name);
            json.field("kind", p.isTypeParam ? "typeParam" : "interface");
            json.field("interface", p.interfaces.empty() ? std::string() : p.interfaces[0]);
            if (p.entryPoint >= 0) json.field("entryPoint", p.entryPoint);
            if (!p.argument.empty()) json.field("argument", p.argument);
            json.endObject();
        }
        json.endArray();
    }
    json.endObject();
    return json.text();
}

}  // namespace facet::compiler
