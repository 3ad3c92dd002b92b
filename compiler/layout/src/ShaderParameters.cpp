// Which declarations are shader parameters: what the program layout is computed from.
#include "EntrySubstitution.h"
#include "facet/compiler/layout/ProgramBindingLayout.h"

namespace facet::compiler::layout {

using namespace ast;

namespace {

Type* checkedType(const Decl* decl) { return decl->checked ? decl->checked->type : nullptr; }

/// An interface-typed parameter (its checked type is a generic parameter the checker made for it).
bool isExistential(const Decl* decl) {
    Type* t = checkedType(decl);
    return t && t->kind == TypeKind::GenericParam && t->decl && t->decl->parent == decl;
}

void collect(const ContainerDecl& container, std::vector<ShaderParameter>& out) {
    for (Decl* member : container.members) {
        if (auto* ns = member->as<NamespaceDecl>()) {
            collect(*ns, out);
        } else if (auto* cb = member->as<CBufferDecl>()) {
            ShaderParameter p;
            p.name = std::string(cb->name.text());
            p.span = {cb->name.loc, uint32_t(cb->name.text().size())};
            p.isCBuffer = true;
            for (Decl* field : cb->members)
                if (auto* var = field->as<VarDecl>())
                    p.cbufferFields.push_back({var->name.text(), var, checkedType(var), var->modifiers});
            out.push_back(std::move(p));
        } else if (auto* var = member->as<VarDecl>()) {
            // `static` and `groupshared` globals are the shader's own storage; a global `const` is a constant
            // (Slang's reading), not something the application sets.
            const ModifierSet& m = var->modifiers;
            if (m.has(ModifierKind::Static) || m.has(ModifierKind::Groupshared) || m.has(ModifierKind::Const)) continue;
            ShaderParameter p;
            p.name = std::string(var->name.text());
            p.span = {var->name.loc, uint32_t(var->name.text().size())};
            p.type = checkedType(var);
            p.modifiers = m;
            p.pendingData = isExistential(var);
            out.push_back(std::move(p));
        }
    }
}

}  // namespace

std::vector<ShaderParameter> globalParameters(const ModuleDecl& module) {
    std::vector<ShaderParameter> out;
    collect(module, out);
    return out;
}

std::vector<ShaderParameter> entryPointParameters(const FuncDecl& entry, SemanticChecker& checker,
                                                  const std::vector<GenericArg>& genericArgs) {
    const Substitution subst = entrySubstitution(entry, genericArgs);
    std::vector<ShaderParameter> out;
    for (ParamDecl* param : entry.params) {
        Type* type = checkedType(param);
        if (type) type = checker.substitute(type, subst);
        bool resource = type && type->kind == TypeKind::Resource && type->resource != ResourceKind::String;
        // Varying inputs are the pipeline's, not parameters; `uniform` ones and resources are the application's.
        if (!param->modifiers.has(ModifierKind::Uniform) && !resource) continue;
        ShaderParameter p;
        p.name = std::string(param->name.text());
        p.span = {param->name.loc, uint32_t(param->name.text().size())};
        p.type = type;
        p.modifiers = param->modifiers;
        p.pendingData = isExistential(param);
        out.push_back(std::move(p));
    }
    return out;
}

}  // namespace facet::compiler::layout
