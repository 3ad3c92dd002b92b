// slangc's shape of the reflection JSON (docs/reflection-json.md): each shader parameter with its binding in
// slangc's vocabulary for Vulkan targets, and its type layout as a tree whose fields carry their bindings
// relative to the enclosing value. The values are Facet's own bindings (the program's binding layout), so a
// tool written for slangc's JSON binds a Facet program correctly; GL bindings ride along under "facet:gl".
//
// The vocabulary: plain data is {"kind": "uniform", "offset", "size", "elementStride"}; a descriptor binding
// is {"kind": "descriptorTableSlot", "index", "count" (when not 1)}; a parameter block's descriptor set is
// {"kind": "subElementRegisterSpace", "index"}. A value with several kinds writes "bindings": [...].
#include <cstdint>
#include <vector>

#include "ReflectionJsonParts.h"
#include "facet/compiler/layout/TypeLayout.h"

namespace facet::compiler::reflection {

namespace {

using layout::LayoutKind;
using layout::ProgramBindingLayout;
using layout::ProgramBlock;
using layout::TypeLayout;

/// A block and its nested blocks (indices into the program's blocks, in the order its fields reach them).
struct Scope {
    const ProgramBindingLayout& program;
    size_t index;
    std::vector<size_t> children;
    const ProgramBlock& block() const { return program.blocks[index]; }
};

Scope scopeOf(const ProgramBindingLayout& program, size_t index) {
    Scope scope{program, index, {}};
    for (size_t i = 0; i < program.blocks.size(); ++i)
        if (program.blocks[i].parent == int(index)) scope.children.push_back(i);
    return scope;
}

/// Where a value's bindings start in its block: the slot index (slots in depth-first order, the order
/// BlockBindingLayout assigns them) and the index of its first nested block among the block's children.
struct Cursor {
    uint32_t slot = 0;
    size_t child = 0;
};

uint32_t slotsIn(const TypeLayout& node) {
    switch (node.kind) {
        case LayoutKind::Struct: {
            uint32_t n = 0;
            for (const TypeLayout& f : node.fields) n += slotsIn(f);
            return n;
        }
        case LayoutKind::Array:
            return node.element.empty() ? 0 : slotsIn(node.element[0]);  // one binding, count N
        case LayoutKind::Resource:
            return node.hasResources ? 1 : 0;  // an acceleration structure has no binding here
        case LayoutKind::ConstantBuffer:
            return 1;
        default:
            return 0;  // plain data; a ParameterBlock is a set of its own
    }
}

size_t blocksIn(const TypeLayout& node) {
    switch (node.kind) {
        case LayoutKind::Struct: {
            size_t n = 0;
            for (const TypeLayout& f : node.fields) n += blocksIn(f);
            return n;
        }
        case LayoutKind::Array:
            return node.element.empty() ? 0 : blocksIn(node.element[0]);
        case LayoutKind::ParameterBlock:
            return 1;
        default:
            return 0;
    }
}

Cursor after(Cursor at, const TypeLayout& node) { return {at.slot + slotsIn(node), at.child + blocksIn(node)}; }

/// One resource slot (or an array of one): its GL binding can be named.
bool isOneSlot(const TypeLayout& node) {
    if (node.kind == LayoutKind::Array) return !node.element.empty() && isOneSlot(node.element[0]);
    return (node.kind == LayoutKind::Resource && node.hasResources) || node.kind == LayoutKind::ConstantBuffer;
}

/// One entry of a value's "binding" (or "bindings").
struct BindingEntry {
    enum class Kind { Uniform, Slot, Space } kind = Kind::Uniform;
    int64_t index = 0;  // Uniform: the byte offset
    uint32_t size = 0;  // Uniform: bytes; Slot, Space: how many
    uint32_t stride = 0;
    enum class Gl { None, Slot, BlockUniform, BlockRanges } gl = Gl::None;
    size_t glRef = 0;  // Slot: the slot index in the scope's block; BlockRanges: the block's index
};

BindingEntry uniformEntry(uint32_t offset, uint32_t size, uint32_t stride) {
    BindingEntry e;
    e.index = offset;
    e.size = size;
    e.stride = stride;
    return e;
}

BindingEntry slotEntry(int64_t index, uint32_t count) {
    BindingEntry e;
    e.kind = BindingEntry::Kind::Slot;
    e.index = index;
    e.size = count;
    return e;
}

BindingEntry spaceEntry(int64_t index, size_t block) {
    BindingEntry e;
    e.kind = BindingEntry::Kind::Space;
    e.index = index;
    e.size = 1;
    e.gl = BindingEntry::Gl::BlockRanges;
    e.glRef = block;
    return e;
}

void writeSlotGl(JsonWriter& json, const ProgramBlock& block, size_t slotIndex) {
    const layout::SlotLayout& slot = block.layout.slots[slotIndex];
    json.beginObject("facet:gl");
    layout::GlBindingClass glClass = layout::GlBindingClass::TextureUnit;
    switch (slot.kind) {
        case layout::SlotKind::UniformBuffer:
            glClass = layout::GlBindingClass::UniformBuffer;
            break;
        case layout::SlotKind::StorageBuffer:
            glClass = layout::GlBindingClass::StorageBuffer;
            break;
        case layout::SlotKind::StorageImage:
        case layout::SlotKind::StorageTexelBuffer:
            glClass = layout::GlBindingClass::ImageUnit;
            break;
        case layout::SlotKind::CombinedTextureSampler:
        case layout::SlotKind::UniformTexelBuffer:
            break;
        case layout::SlotKind::SampledTexture:
        case layout::SlotKind::Sampler: {
            // Separate textures and samplers reach GL through combined pairs: the units this slot takes part in.
            const bool texture = slot.kind == layout::SlotKind::SampledTexture;
            std::vector<int64_t> units;
            for (const layout::CombinedPair& p : block.layout.combinedPairs)
                if ((texture ? p.textureSlot : p.samplerSlot) == slotIndex)
                    units.push_back(block.glBaseOf(layout::GlBindingClass::TextureUnit) + p.glUnit);
            json.field("class", glClassKey(layout::GlBindingClass::TextureUnit));
            json.numbers("units", units);
            json.endObject();
            return;
        }
    }
    json.field("class", glClassKey(glClass));
    json.field("index", block.glBaseOf(glClass) + slot.glIndex);
    if (slot.count != 1) json.field("count", slot.count);
    json.endObject();
}

void writeEntryBody(JsonWriter& json, const BindingEntry& e, const Scope& scope) {
    switch (e.kind) {
        case BindingEntry::Kind::Uniform:
            json.field("kind", "uniform");
            json.field("offset", e.index);
            json.field("size", e.size);
            json.field("elementStride", e.stride);
            break;
        case BindingEntry::Kind::Slot:
        case BindingEntry::Kind::Space:
            json.field("kind", e.kind == BindingEntry::Kind::Slot ? "descriptorTableSlot" : "subElementRegisterSpace");
            json.field("index", e.index);
            if (e.size != 1) json.field("count", e.size);
            break;
    }
    switch (e.gl) {
        case BindingEntry::Gl::None:
            break;
        case BindingEntry::Gl::Slot:
            writeSlotGl(json, scope.block(), e.glRef);
            break;
        case BindingEntry::Gl::BlockUniform:
            json.beginObject("facet:gl");
            json.field("class", glClassKey(layout::GlBindingClass::UniformBuffer));
            json.field("index", scope.block().glBaseOf(layout::GlBindingClass::UniformBuffer));
            json.endObject();
            break;
        case BindingEntry::Gl::BlockRanges: {
            const ProgramBlock& b = scope.program.blocks[e.glRef];
            json.beginObject("facet:gl");
            writeGlBases(json, "base", b.glBase);
            writeGlBases(json, "count", b.layout.glRange);
            json.endObject();
            break;
        }
    }
}

/// slangc's rule: one kind of resource is "binding": {...}, several are "bindings": [{...}, ...].
void writeEntries(JsonWriter& json, const std::vector<BindingEntry>& entries, const Scope& scope) {
    if (entries.empty()) return;
    if (entries.size() == 1) {
        json.beginObject("binding", true);
        writeEntryBody(json, entries[0], scope);
        json.endObject();
        return;
    }
    json.beginArray("bindings");
    for (const BindingEntry& e : entries) {
        json.beginObject({}, true);
        writeEntryBody(json, e, scope);
        json.endObject();
    }
    json.endArray();
}

/// The bindings of a value starting at `at`: its bytes, its descriptor bindings (indices counted from
/// `slotOrigin`, so relative to the enclosing value, or absolute in the set when it is -1 for the loose
/// parameters, whose set starts with its uniform buffer at binding 0), and a nested block's set, relative
/// to the set of the block that holds it.
std::vector<BindingEntry> bindingsOf(const TypeLayout& node, const Scope& scope, Cursor at, int64_t slotOrigin) {
    std::vector<BindingEntry> entries;
    if (node.hasData)
        entries.push_back(uniformEntry(node.offset, node.size, node.kind == LayoutKind::Array ? node.arrayStride : 0));
    if (uint32_t slots = slotsIn(node)) {
        BindingEntry e = slotEntry(int64_t(at.slot) - slotOrigin, slots);
        if (isOneSlot(node) && at.slot < scope.block().layout.slots.size()) {
            e.size = 1;  // an array of resources is one binding of N descriptors (the count is in its type)
            e.gl = BindingEntry::Gl::Slot;
            e.glRef = at.slot;
        }
        entries.push_back(e);
    }
    if (node.kind == LayoutKind::ParameterBlock && at.child < scope.children.size()) {
        size_t child = scope.children[at.child];
        entries.push_back(spaceEntry(int64_t(scope.program.blocks[child].vkSet) - int64_t(scope.block().vkSet), child));
    }
    return entries;
}

const char* scalarTypeName(ast::ScalarKind k) {
    switch (k) {
        case ast::ScalarKind::Bool:
            return "bool";
        case ast::ScalarKind::Int:
            return "int32";
        case ast::ScalarKind::UInt:
            return "uint32";
        case ast::ScalarKind::Int64:
            return "int64";
        case ast::ScalarKind::UInt64:
            return "uint64";
        case ast::ScalarKind::Half:
            return "float16";
        case ast::ScalarKind::Float:
            return "float32";
        case ast::ScalarKind::Double:
            return "float64";
    }
    return "unknown";
}

void writeScalar(JsonWriter& json, std::string_view key, ast::ScalarKind k) {
    json.beginObject(key);
    json.field("kind", "scalar");
    json.field("scalarType", scalarTypeName(k));
    json.endObject();
}

/// A texture's result type (float4 in Texture2D<float4>): a scalar or a vector.
void writeResultType(JsonWriter& json, const ast::Type* type) {
    if (type == nullptr) return;
    if (type->kind == ast::TypeKind::Scalar) {
        writeScalar(json, "resultType", type->scalar);
    } else if (type->kind == ast::TypeKind::Vector) {
        json.beginObject("resultType");
        json.field("kind", "vector");
        json.field("elementCount", type->cols);
        writeScalar(json, "elementType", type->scalar);
        json.endObject();
    }
}

void writeResourceKind(JsonWriter& json, const TypeLayout& node) {
    using ast::ResourceKind;
    const ResourceKind r = node.type ? node.type->resource : ResourceKind::Texture2D;
    if (r == ResourceKind::SamplerState || r == ResourceKind::SamplerComparisonState) {
        json.field("kind", "samplerState");
        return;
    }
    const char* shape = "unknown";
    bool array = false;
    switch (ast::combinedTextureKind(r)) {
        case ResourceKind::Texture1DArray:
        case ResourceKind::RWTexture1DArray:
            array = true;
            [[fallthrough]];
        case ResourceKind::Texture1D:
        case ResourceKind::RWTexture1D:
            shape = "texture1D";
            break;
        case ResourceKind::Texture2DArray:
        case ResourceKind::RWTexture2DArray:
            array = true;
            [[fallthrough]];
        case ResourceKind::Texture2D:
        case ResourceKind::RWTexture2D:
            shape = "texture2D";
            break;
        case ResourceKind::Texture3D:
        case ResourceKind::RWTexture3D:
            shape = "texture3D";
            break;
        case ResourceKind::TextureCubeArray:
            array = true;
            [[fallthrough]];
        case ResourceKind::TextureCube:
            shape = "textureCube";
            break;
        case ResourceKind::StructuredBuffer:
        case ResourceKind::RWStructuredBuffer:
            shape = "structuredBuffer";
            break;
        case ResourceKind::ByteAddressBuffer:
        case ResourceKind::RWByteAddressBuffer:
            shape = "byteAddressBuffer";
            break;
        case ResourceKind::Buffer:
        case ResourceKind::RWBuffer:
            shape = "textureBuffer";
            break;
        case ResourceKind::RaytracingAccelerationStructure:
            shape = "accelerationStructure";
            break;
        default:
            break;
    }
    json.field("kind", "resource");
    json.field("baseShape", shape);
    if (array) json.field("array", true);
    if (ast::isCombinedSampler(r)) json.field("combined", true);  // slangc's form for Sampler2D
    if (node.writable) json.field("access", "readWrite");
}

void writeType(JsonWriter& json, std::string_view key, const TypeLayout& node, const Scope& scope, Cursor at);

/// A value's layout: {name, type, binding} (a field, as slangc writes fields) or {name, binding, type} (a
/// parameter, as slangc writes parameters).
void writeVar(JsonWriter& json, const TypeLayout& node, const Scope& scope, Cursor at, int64_t slotOrigin,
              bool parameterOrder) {
    std::vector<BindingEntry> entries = bindingsOf(node, scope, at, slotOrigin);
    json.beginObject();
    json.field("name", node.name);
    if (parameterOrder) writeEntries(json, entries, scope);
    writeType(json, "type", node, scope, at);
    if (!parameterOrder) writeEntries(json, entries, scope);
    json.endObject();
}

/// The inside of a parameter block's type: its element with the bindings relative to the block's set (the
/// element's descriptors start at binding 1: binding 0 is the block's uniform buffer, reserved even when the
/// block has no plain data), the container (uniform buffer and set) and the element variable.
void writeBlockTypeBody(JsonWriter& json, const ProgramBindingLayout& program, size_t blockIndex) {
    const Scope scope = scopeOf(program, blockIndex);
    const layout::BlockBindingLayout& b = scope.block().layout;
    json.field("kind", "parameterBlock");
    writeType(json, "elementType", b.data, scope, {});
    std::vector<BindingEntry> container;
    if (b.uniformSize > 0) {
        BindingEntry ubo = slotEntry(b.uniformVkBinding, 1);
        ubo.gl = BindingEntry::Gl::BlockUniform;
        container.push_back(ubo);
    }
    BindingEntry set = spaceEntry(0, blockIndex);
    set.gl = BindingEntry::Gl::None;
    container.push_back(set);
    json.beginObject("containerVarLayout");
    writeEntries(json, container, scope);
    json.endObject();
    std::vector<BindingEntry> element;
    if (b.uniformSize > 0) element.push_back(uniformEntry(0, b.uniformSize, 0));
    if (!b.slots.empty()) element.push_back(slotEntry(b.uniformVkBinding + 1, uint32_t(b.slots.size())));
    json.beginObject("elementVarLayout");
    writeType(json, "type", b.data, scope, {});
    writeEntries(json, element, scope);
    json.endObject();
}

void writeType(JsonWriter& json, std::string_view key, const TypeLayout& node, const Scope& scope, Cursor at) {
    json.beginObject(key);
    switch (node.kind) {
        case LayoutKind::Scalar:
            json.field("kind", "scalar");
            json.field("scalarType", scalarTypeName(node.type ? node.type->scalar : ast::ScalarKind::Float));
            break;
        case LayoutKind::Vector:
            json.field("kind", "vector");
            json.field("elementCount", node.type ? node.type->cols : 0);
            writeScalar(json, "elementType", node.type ? node.type->scalar : ast::ScalarKind::Float);
            break;
        case LayoutKind::Matrix:
            json.field("kind", "matrix");
            json.field("rowCount", node.type ? node.type->rows : 0);
            json.field("columnCount", node.type ? node.type->cols : 0);
            writeScalar(json, "elementType", node.type ? node.type->scalar : ast::ScalarKind::Float);
            break;
        case LayoutKind::Array:
            json.field("kind", "array");
            json.field("elementCount", node.arrayCount);
            if (!node.element.empty()) writeType(json, "elementType", node.element[0], scope, at);
            if (node.hasData) json.field("uniformStride", node.arrayStride);
            break;
        case LayoutKind::Struct: {
            json.field("kind", "struct");
            if (node.type) json.field("name", ast::typeName(node.type));
            json.beginArray("fields");
            Cursor field = at;
            for (const TypeLayout& f : node.fields) {
                writeVar(json, f, scope, field, at.slot, false);
                field = after(field, f);
            }
            json.endArray();
            break;
        }
        case LayoutKind::Resource:
            writeResourceKind(json, node);
            if (!node.element.empty()) {
                writeType(json, "resultType", node.element[0], scope, at);  // a structured buffer's std430 element
            } else if (node.type && node.type->kind == ast::TypeKind::Resource) {
                writeResultType(json, node.type->element);
            }
            break;
        case LayoutKind::ConstantBuffer: {
            json.field("kind", "constantBuffer");
            if (node.element.empty()) break;
            writeType(json, "elementType", node.element[0], scope, at);
            BindingEntry ubo = slotEntry(0, 1);
            if (at.slot < scope.block().layout.slots.size()) {
                ubo.gl = BindingEntry::Gl::Slot;
                ubo.glRef = at.slot;
            }
            json.beginObject("containerVarLayout");
            writeEntries(json, {ubo}, scope);
            json.endObject();
            json.beginObject("elementVarLayout");
            writeType(json, "type", node.element[0], scope, at);
            writeEntries(json, {uniformEntry(0, node.element[0].size, 0)}, scope);
            json.endObject();
            break;
        }
        case LayoutKind::ParameterBlock:
            if (at.child < scope.children.size()) {
                writeBlockTypeBody(json, scope.program, scope.children[at.child]);
            } else {
                json.field("kind", "parameterBlock");
            }
            break;
    }
    json.endObject();
}

bool belongsTo(const ProgramBlock& loose, size_t field, int entryPoint) {
    int owner = field < loose.fieldEntryPoints.size() ? loose.fieldEntryPoints[field] : -1;
    return owner == entryPoint;
}

}  // namespace

void writeSlangParameters(JsonWriter& json, const CompiledProgram& program, int entryPoint, bool always) {
    const ProgramBindingLayout& bindings = program.bindings;
    size_t count = 0;
    for (const ProgramBlock& b : bindings.blocks) {
        if (b.loose) {
            for (size_t i = 0; i < b.layout.data.fields.size(); ++i) count += belongsTo(b, i, entryPoint);
        } else if (b.parent < 0 && b.entryPoint == entryPoint) {
            ++count;
        }
    }
    // Unspecialized interface-typed parameters (a program laid out without arguments): slangc's existential
    // slots, one type parameter and one object parameter each, numbered in specialization order.
    std::vector<size_t> existential;
    for (size_t i = 0; i < program.specializationParams.size(); ++i) {
        const SpecializationParamInfo& p = program.specializationParams[i];
        if (!p.isTypeParam && p.argument.empty() && p.entryPoint == entryPoint) existential.push_back(i);
    }
    count += existential.size();
    if (count == 0 && !always) return;
    json.beginArray("parameters");
    // Loose parameters first (Facet's binding order): their bytes at offsets of the $Globals uniform buffer
    // (set 0, binding 0), their descriptors at their bindings in set 0.
    for (size_t bi = 0; bi < bindings.blocks.size(); ++bi) {
        const ProgramBlock& b = bindings.blocks[bi];
        if (!b.loose) continue;
        const Scope scope = scopeOf(bindings, bi);
        Cursor at;
        const std::vector<TypeLayout>& fields = b.layout.data.fields;
        for (size_t i = 0; i < fields.size(); ++i) {
            if (belongsTo(b, i, entryPoint))
                writeVar(json, fields[i], scope, at, -int64_t(b.layout.uniformVkBinding) - 1, true);
            at = after(at, fields[i]);
        }
    }
    for (size_t bi = 0; bi < bindings.blocks.size(); ++bi) {
        const ProgramBlock& b = bindings.blocks[bi];
        if (b.loose || b.parent >= 0 || b.entryPoint != entryPoint) continue;
        const Scope scope = scopeOf(bindings, bi);
        json.beginObject();
        json.field("name", b.parameterName);
        writeEntries(json, {spaceEntry(b.vkSet, bi)}, scope);
        json.beginObject("type");
        writeBlockTypeBody(json, bindings, bi);
        json.endObject();
        json.endObject();
    }
    for (size_t i : existential) {
        const SpecializationParamInfo& p = program.specializationParams[i];
        json.beginObject();
        json.field("name", p.name);
        json.beginArray("bindings");
        for (const char* kind : {"existentialTypeParam", "existentialObjectParam"}) {
            json.beginObject({}, true);
            json.field("kind", kind);
            json.field("index", int64_t(i));
            json.endObject();
        }
        json.endArray();
        json.beginObject("type", true);
        json.field("kind", "interface");
        json.field("name", p.interfaces.empty() ? std::string() : p.interfaces[0]);
        json.endObject();
        json.endObject();
    }
    json.endArray();
}

}  // namespace facet::compiler::reflection
