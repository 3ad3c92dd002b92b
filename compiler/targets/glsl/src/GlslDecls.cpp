// Names for everything, struct declarations, plain globals and the stage interface.
#include "GlslWriter.h"

namespace facet::compiler::targets {

namespace {

std::string baseName(const std::string& name) {
    std::string base = name.substr(0, name.find('<'));
    for (char& c : base)
        if (c == '.') c = '_';
    return base;
}

bool isInteger(const ir::Type* t) {
    while (t && t->kind == TypeKind::Array) t = t->element;
    return t && (t->kind == TypeKind::Scalar || t->kind == TypeKind::Vector) &&
           (t->scalar == ScalarKind::Int || t->scalar == ScalarKind::UInt);
}

}  // namespace

void GlslWriter::nameEverything() {
    for (const ir::StructDef* s : m_module.structs) {
        m_structNames[s->type] = m_names.unique(baseName(s->name));
        NameTable fields;
        std::vector<std::string>& names = m_fieldNames[s->type];
        for (const ir::Field& f : s->fields) names.push_back(fields.unique(f.name));
    }
    for (const ir::Global* g : m_module.globals) {
        const passes::InterfaceVariable* v = m_interface.find(g);
        m_globalNames[g] = v && v->isBuiltin ? g->name : m_names.unique(g->name);
    }
    for (const ir::Function* f : m_module.functions)
        m_functionNames[f] = f == m_interface.main ? "main" : m_names.unique(baseName(f->qualifiedName));
}

std::string GlslWriter::structName(const ir::Type* type, SourceLoc at) {
    auto it = m_structNames.find(type);
    if (it != m_structNames.end()) return it->second;
    return internalError(at, "the struct " + ast::typeName(type) + " has no fields left after resource legalization"),
           "int";
}

std::string GlslWriter::fieldName(const ir::Type* structType, uint32_t index, SourceLoc at) {
    auto it = m_fieldNames.find(structType);
    if (it == m_fieldNames.end() || index >= it->second.size())
        return internalError(at, "field " + std::to_string(index) + " of " + ast::typeName(structType)), "x";
    return it->second[index];
}

std::string GlslWriter::globalName(const ir::Global* g) const {
    auto it = m_globalNames.find(g);
    return it != m_globalNames.end() ? it->second : g->name;
}

std::string GlslWriter::structDecls() {
    std::string out;
    for (const ir::StructDef* s : m_module.structs) {
        SourceLoc at = s->decl ? s->decl->span.begin : SourceLoc{};
        out += "\nstruct " + structName(s->type, at) + " {\n";
        for (uint32_t i = 0; i < s->fields.size(); ++i) {
            const ir::Field& f = s->fields[i];
            SourceLoc fieldAt = f.decl ? f.decl->span.begin : at;
            if (f.columnMajor) unsupported(fieldAt, "column_major fields");
            if (f.type && f.type->kind == TypeKind::Resource)
                internalError(fieldAt, "a resource field left in struct " + s->name);
            out += "    " + typeName(f.type, fieldAt) + " " + fieldName(s->type, i, fieldAt) + ";\n";
        }
        // GLSL has no empty structs; a struct of methods only (an IBxDF without data) gets one unused member.
        if (s->fields.empty()) out += "    int empty;\n";
        out += "};\n";
    }
    return out;
}

std::string GlslWriter::globalDecls() {
    std::string out;
    for (const ir::Global* g : m_module.globals) {
        if (m_interface.find(g) || m_resources.findResource(g) || m_resources.findUniformBlock(g)) continue;
        SourceLoc at = g->decl ? g->decl->span.begin : SourceLoc{};
        const std::string decl = typeName(g->type, at) + " " + globalName(g);
        switch (g->kind) {
            case ir::GlobalKind::StaticConst:
                if (!g->init) {
                    unsupported(at, "a static const without a value");
                    break;
                }
                out += "const " + decl + " = " + expr(g->init) + ";\n";
                break;
            case ir::GlobalKind::Static:
                out += decl + (g->init ? " = " + expr(g->init) : std::string()) + ";\n";
                break;
            case ir::GlobalKind::Groupshared:
                if (g->init) unsupported(at, "an initializer on a groupshared variable");
                out += "shared " + decl + ";\n";
                break;
            default:
                break;  // loose uniforms and cbuffer members: uniform blocks (GlslBindings.cpp)
        }
    }
    return out.empty() ? out : "\n" + out;
}

std::string GlslWriter::interfaceDecls() {
    std::string out;
    for (const passes::InterfaceVariable& v : m_interface.variables) {
        if (v.isBuiltin) continue;
        SourceLoc at{};
        std::string qualifier;
        const bool interpolated =
            (m_stage == ir::Stage::Fragment && v.isInput) || (m_stage == ir::Stage::Vertex && !v.isInput);
        if (interpolated) {
            if (isInteger(v.global->type) || v.interpolation == ir::Interpolation::Flat)
                qualifier = "flat ";
            else if (v.interpolation == ir::Interpolation::NoPerspective)
                qualifier = "noperspective ";
            else if (v.interpolation == ir::Interpolation::Centroid)
                qualifier = "centroid ";
            else if (v.interpolation == ir::Interpolation::Sample)
                qualifier = "sample ";
        }
        out += "layout(location = " + std::to_string(v.location) + ") " + qualifier + (v.isInput ? "in " : "out ") +
               typeName(v.global->type, at) + " " + globalName(v.global) + ";\n";
    }
    return out.empty() ? out : "\n" + out;
}

}  // namespace facet::compiler::targets
