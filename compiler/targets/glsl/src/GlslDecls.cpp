// Names for everything, struct declarations, plain globals and the stage interface.
#include "GlslWriter.h"
#include "facet/compiler/passes/IrUtil.h"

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
        // An instance of a generic struct (`LightPair<A,B>`) gets a suffix that depends on its arguments only,
        // so every stage of a program names it alike: GL matches the struct types of blocks by name.
        std::string name = baseName(s->name);
        if (s->name.find('<') != std::string::npos) {
            uint32_t hash = 2166136261u;
            for (char c : s->name) hash = (hash ^ uint8_t(c)) * 16777619u;
            static const char kHex[] = "0123456789abcdef";
            name += "_";
            for (int i = 0; i < 4; ++i) name += kHex[(hash >> (4 * i)) & 15];
        }
        m_structNames[s->type] = m_names.unique(name);
        NameTable fields;
        std::vector<std::string>& names = m_fieldNames[s->type];
        for (const ir::Field& f : s->fields) names.push_back(fields.unique(f.name));
    }
    for (const ir::Global* g : m_module.globals) {
        const passes::InterfaceVariable* v = m_interface.find(g);
        m_globalNames[g] = v && v->isBuiltin ? g->name : m_names.unique(g->name);
    }
    // Loose uniforms are members of one block whose member list is this stage's own (only what it uses), so
    // the block is named per stage and read through an instance name: GL would otherwise ask every stage's
    // block of that name to have the same members, and refuse anonymous members repeated across blocks.
    NameTable members;
    for (const ir::Global* g : m_module.globals) {
        if (g->kind != ir::GlobalKind::Uniform || m_interface.find(g) || m_resources.findResource(g) ||
            m_resources.findUniformBlock(g))
            continue;
        if (!passes::holdsData(m_module, g->type)) {
            m_datalessLoose.insert(g);  // keeps its plain name
            continue;
        }
        if (m_looseInstance.empty()) m_looseInstance = m_names.unique("globals");
        m_looseMemberNames[g] = members.unique(g->name);
        m_globalNames[g] = m_looseInstance + "." + m_looseMemberNames[g];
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
            if (f.type && f.type->kind == TypeKind::Resource)
                internalError(fieldAt, "a resource field left in struct " + s->name);
            std::string type = typeName(f.type, fieldAt);
            auto transposedName = [](const ir::Type* m) {
                return std::string(m->scalar == ScalarKind::Double ? "dmat" : "mat") + std::to_string(m->cols) +
                       (m->rows == m->cols ? "" : "x" + std::to_string(m->rows));
            };
            if (f.columnMajor && f.type->kind == TypeKind::Matrix && !isArrayMatrix(f.type)) {
                // GLSL takes no layout qualifiers on struct members: a column_major field is stored as the
                // transposed GLSL matrix (its columns are the HLSL columns) and read through transpose().
                type = transposedName(f.type);
            } else if (f.columnMajor && f.type->kind == TypeKind::Array && f.type->count.isConst() &&
                       f.type->element->kind == TypeKind::Matrix && !isArrayMatrix(f.type->element)) {
                // An array of them: each element stored transposed, read as transpose(a[i]).
                type = transposedName(f.type->element) + "[" + std::to_string(f.type->count.value) + "]";
            } else if (f.columnMajor && f.type->kind != TypeKind::Scalar && f.type->kind != TypeKind::Vector) {
                unsupported(fieldAt, "column_major on a field of type " + ast::typeName(f.type));
            }
            out += "    " + type + " " + fieldName(s->type, i, fieldAt) + ";\n";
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
        if (v.isBuiltin) {
            if (!v.extension.empty()) needExtension(v.extension);
            if (!v.redeclaration.empty()) out += v.redeclaration + "\n";
            continue;
        }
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
        const std::string index = v.blendIndex >= 0 ? ", index = " + std::to_string(v.blendIndex) : "";
        out += "layout(location = " + std::to_string(v.location) + index + ") " + qualifier + (v.isInput ? "in " : "out ") +
               typeName(v.global->type, at) + " " + globalName(v.global) + ";\n";
    }
    return out.empty() ? out : "\n" + out;
}

}  // namespace facet::compiler::targets
