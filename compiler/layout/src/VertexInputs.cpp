// The vertex entry point's input locations, numbered as LegalizeEntryPoint numbers them (see VertexInputs.h);
// tests/rhi-reflect checks the two agree through the GLSL they produce.
#include "facet/compiler/layout/VertexInputs.h"

#include <cctype>

#include "EntrySubstitution.h"

namespace facet::compiler::layout {

using namespace ast;

namespace {

std::string semanticOf(const ArenaSpan<Semantic*>& semantics) {
    for (const Semantic* s : semantics)
        if (s->semanticKind == SemanticKind::Semantic) return std::string(s->name.text());
    return {};
}

/// A system value (SV_VertexID, ...) is a GLSL builtin, not a located input; SV_Target<n> is located at n.
bool isSystemValue(const std::string& semantic, int& targetIndex) {
    std::string upper = semantic;
    for (char& c : upper) c = char(std::toupper(static_cast<unsigned char>(c)));
    if (upper.rfind("SV_", 0) != 0) return false;
    size_t digits = upper.size();
    while (digits > 0 && std::isdigit(static_cast<unsigned char>(upper[digits - 1]))) --digits;
    if (upper.substr(0, digits) != "SV_TARGET") return true;
    targetIndex = digits == upper.size() ? 0 : std::stoi(upper.substr(digits));
    return false;
}

uint32_t locationsOf(const Type* t) {
    if (t->kind == TypeKind::Matrix) return t->rows;
    if (t->kind == TypeKind::Array && t->count.isConst()) return uint32_t(t->count.value) * locationsOf(t->element);
    return 1;
}

class Collector {
public:
    explicit Collector(SemanticChecker& checker) : m_checker(checker) {}

    void add(Type* type, const std::string& semantic, const std::string& name, uint32_t depth = 0) {
        if (!type || depth > 64) return;
        if (type->kind == TypeKind::Struct) {
            for (const FieldInfo& field : m_checker.fieldsOf(type)) {
                std::string own = field.decl ? semanticOf(field.decl->semantics) : std::string();
                std::string fieldName(field.name);
                add(field.type, own.empty() ? semantic : own, name.empty() ? fieldName : name + "." + fieldName,
                    depth + 1);
            }
            return;
        }
        int target = -1;
        if (isSystemValue(semantic, target)) return;
        VertexInput input;
        input.name = name;
        input.semantic = semantic;
        input.type = type;
        input.locationCount = locationsOf(type);
        const Type* leaf = type;
        while (leaf->kind == TypeKind::Array && leaf->element) leaf = leaf->element;
        input.scalar = leaf->scalar;
        input.components = leaf->kind == TypeKind::Scalar ? 1 : leaf->cols;
        if (target >= 0) {
            input.location = uint32_t(target);
        } else {
            input.location = m_next;
            m_next += input.locationCount;
        }
        m_inputs.push_back(std::move(input));
    }

    std::vector<VertexInput> take() { return std::move(m_inputs); }

private:
    SemanticChecker& m_checker;
    std::vector<VertexInput> m_inputs;
    uint32_t m_next = 0;
};

}  // namespace

std::vector<VertexInput> vertexInputs(const FuncDecl& entry, SemanticChecker& checker,
                                      const std::vector<GenericArg>& genericArgs) {
    const Substitution subst = entrySubstitution(entry, genericArgs);
    Collector collector(checker);
    for (size_t i = 0; i < entry.params.size(); ++i) {
        const ParamDecl* param = entry.params[i];
        Type* type = entry.checked && i < entry.checked->paramTypes.size() ? entry.checked->paramTypes[i]
                     : param->checked                                       ? param->checked->type
                                                                            : nullptr;
        if (!type) continue;
        type = checker.substitute(type, subst);
        // Uniform parameters and resources are bindings (ShaderParameters.cpp); `out` parameters are outputs.
        const ModifierSet& m = param->modifiers;
        const bool resource = type->kind == TypeKind::Resource;
        const bool outOnly = m.has(ModifierKind::Out) && !m.has(ModifierKind::In) && !m.has(ModifierKind::InOut);
        if (m.has(ModifierKind::Uniform) || resource || outOnly) continue;
        const std::string name = type->kind == TypeKind::Struct ? std::string() : std::string(param->name.text());
        collector.add(type, semanticOf(param->semantics), name);
    }
    return collector.take();
}

}  // namespace facet::compiler::layout
