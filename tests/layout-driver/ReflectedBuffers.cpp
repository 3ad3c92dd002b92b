#include "ReflectedBuffers.h"

namespace facet::layoutdriver {

using namespace facet::compiler;
using layout::GlBindingClass;
using layout::LayoutKind;

namespace {

std::string join(const std::string& path, const std::string& name) { return path.empty() ? name : path + "." + name; }

void flattenNode(const layout::TypeLayout& node, const std::string& path, uint32_t offset,
                 std::vector<layout::UniformField>& out) {
    layout::UniformField f;
    f.path = path;
    f.offset = offset;
    f.size = node.size;
    f.type = node.type;
    f.kind = node.kind;
    f.arrayCount = node.arrayCount;
    f.arrayStride = node.arrayStride;
    f.matrixStride = node.matrixStride;
    f.matrixLayout = node.matrixLayout;
    out.push_back(f);
    flattenFields(node, path, offset, out);
}

}  // namespace

void flattenFields(const layout::TypeLayout& node, const std::string& path, uint32_t base,
                   std::vector<layout::UniformField>& out) {
    if (node.kind == LayoutKind::Struct) {
        for (const layout::TypeLayout& field : node.fields)
            if (field.hasData) flattenNode(field, join(path, field.name), base + field.offset, out);
    } else if (node.kind == LayoutKind::Array && !node.element.empty()) {
        for (uint32_t i = 0; i < node.arrayCount; ++i)
            flattenNode(node.element[0], path + "[" + std::to_string(i) + "]", base + i * node.arrayStride, out);
    }
}

namespace {

/// A nested ConstantBuffer<U> or a StructuredBuffer<T> slot as a buffer of its element's fields.
bool slotBuffer(const layout::ProgramBlock& block, const layout::SlotLayout& slot, ReflectedBuffer& out) {
    const bool uniform = slot.kind == layout::SlotKind::UniformBuffer;
    if (!uniform && slot.kind != layout::SlotKind::StorageBuffer) return false;
    if (slot.count != 1 || slot.resource.element.empty()) return false;
    const layout::TypeLayout& element = slot.resource.element[0];
    if (element.kind != LayoutKind::Struct || !element.hasData) return false;
    out.label = block.parameterName + (block.loose ? "" : "." + slot.name) +
                (uniform ? " (ConstantBuffer element, std140)" : " (StructuredBuffer element, std430)");
    if (block.loose) out.label = slot.name + out.label.substr(block.parameterName.size());
    out.kind = uniform ? BufferKind::Uniform : BufferKind::Storage;
    out.vkSet = block.vkSet;
    out.vkBinding = slot.vkBinding;
    out.glBinding =
        block.glBaseOf(uniform ? GlBindingClass::UniformBuffer : GlBindingClass::StorageBuffer) + slot.glIndex;
    out.size = layout::alignUp(element.size, element.alignment);
    out.alignment = element.alignment;
    flattenFields(element, "", 0, out.fields);
    return true;
}

std::string describeBlocks(const layout::ProgramBindingLayout& bindings) {
    std::string out;
    for (const layout::ProgramBlock& b : bindings.blocks) {
        out += "  block '" + b.parameterName + "' set " + std::to_string(b.vkSet) + ", uniform size " +
               std::to_string(b.layout.uniformSize) + ", GL UBO base " +
               std::to_string(b.glBaseOf(GlBindingClass::UniformBuffer)) + ", SSBO base " +
               std::to_string(b.glBaseOf(GlBindingClass::StorageBuffer)) + "\n";
        for (const layout::SlotLayout& s : b.layout.slots)
            out += "    slot '" + s.name + "' " + layout::slotKindName(s.kind) + " vk binding " +
                   std::to_string(s.vkBinding) + ", GL index " + std::to_string(s.glIndex) + "\n";
    }
    return out;
}

}  // namespace

SessionDesc shapeSessionDesc() {
    SessionDesc desc;
    for (const char* dir : {"brdf", "materials", "lights", "scene"})
        desc.searchPaths.push_back(std::string(FACET_SHADERLIB_DIR) + "/" + dir);
    return desc;
}

Result<CompiledShape> compileShape(Session& session, const Shape& shape, Target target) {
    Result<Module*> module = session.loadModuleFromSource(shape.path, shape.source);
    if (!module.ok()) return module.error();
    Result<EntryPointRef> entry = session.findEntryPoint(*module.value(), "computeMain");
    if (!entry.ok()) return entry.error();
    ProgramRequest request;
    request.entryPoints = {entry.value()};
    request.target = target;
    for (const std::string& arg : shape.typeArgs) {
        Result<TypeRef> type = session.findType(*module.value(), arg);
        if (!type.ok()) return type.error();
        request.args.push_back(SpecializationArg::ofType(type.value()));
    }
    Result<const CompiledProgram*> program = session.compileProgram(request);
    if (!program.ok()) return program.error();
    if (program.value()->kernels.size() != 1) return makeError("expected one kernel");

    CompiledShape out;
    out.code = program.value()->kernels[0].code;
    out.spirv = program.value()->kernels[0].spirv;
    out.blocks = describeBlocks(program.value()->bindings);
    for (const layout::ProgramBlock& block : program.value()->bindings.blocks) {
        if (block.layout.uniformSize > 0) {
            ReflectedBuffer data;
            data.label = block.parameterName + (block.loose ? " (loose uniforms)" : " (ParameterBlock data)");
            data.vkSet = block.vkSet;
            data.vkBinding = block.layout.uniformVkBinding;
            data.glBinding = block.glBaseOf(GlBindingClass::UniformBuffer);  // the data is first in the range
            data.size = block.layout.uniformSize;
            data.alignment = block.layout.data.alignment;
            data.fields = block.layout.uniformFields;
            out.buffers.push_back(std::move(data));
        }
        for (const layout::SlotLayout& slot : block.layout.slots) {
            ReflectedBuffer buffer;
            if (slotBuffer(block, slot, buffer)) out.buffers.push_back(std::move(buffer));
        }
    }
    return out;
}

}  // namespace facet::layoutdriver
