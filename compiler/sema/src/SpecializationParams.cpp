// Interface-typed shader parameters (Slang's existential parameters): a global, a `uniform` entry-point
// parameter, or a ParameterBlock<I> / ConstantBuffer<I> global whose type is an interface `I` is a
// specialization parameter of every program that binds it. The program's specialization arguments name the
// concrete type (global parameters first, then each entry point's, Slang's order) and the parameter is
// compiled as that type: static specialization, every use resolved before the back end.
//
// The checker gives each such parameter a generic type parameter of its own, bounded by the interface (named
// like it, so diagnostics read "IMaterial"), whose `parent` is the parameter's declaration. Uses of the
// parameter are then checked and lowered exactly as uses of a value of a generic type `T : I` are (member
// calls become witness calls), and specialization replaces the parameter by the argument. An entry point's
// parameters join the end of its generic parameter list (after the ones it declares, as in Slang); global
// ones are collected by the program (compiler/api SpecializationParams.cpp) in declaration order, with the
// `type_param T : I;` declarations among them.
#include "CheckerImpl.h"

namespace facet::compiler::sema {

namespace {

bool isEntryPoint(const Decl& decl) {
    for (const Attribute* a : decl.attributes)
        if (a->scope.empty() && (a->name.text() == "shader" || a->name.text() == "numthreads")) return true;
    return false;
}

/// A declaration that the application binds: a global that is not the shader's own storage, or a `uniform`
/// parameter of an entry point (a block-typed one is uniform without the word).
bool isShaderParameterSite(const VarDeclBase& var, bool blockTyped) {
    const ModifierSet& m = var.modifiers;
    if (var.is<VarDecl>()) {
        if (!var.parent || !(var.parent->is<ModuleDecl>() || var.parent->is<NamespaceDecl>())) return false;
        if (static_cast<const VarDecl&>(var).syntax != VarSyntax::Typed) return false;
        return !m.has(ModifierKind::Static) && !m.has(ModifierKind::Groupshared) && !m.has(ModifierKind::Const);
    }
    if (var.is<ParamDecl>())
        return (m.has(ModifierKind::Uniform) || blockTyped) && var.parent && var.parent->is<FuncDecl>() &&
               isEntryPoint(*var.parent);
    return false;
}

}  // namespace

Type* Checker::shaderParameterType(VarDeclBase* var, Type* declared) {
    if (!declared) return declared;
    Type* iface = declared;
    const bool inBlock = declared->kind == TypeKind::Resource &&
                         (declared->resource == ResourceKind::ParameterBlock ||
                          declared->resource == ResourceKind::ConstantBuffer);
    if (!isShaderParameterSite(*var, inBlock)) return declared;
    if (inBlock) iface = declared->element;
    if (!iface || iface->kind != TypeKind::Interface || !iface->decl) return declared;

    auto* param = m_context.make<GenericTypeParamDecl>();
    param->name = Identifier(iface->decl->name.text(), var->name.loc);
    param->span = var->span;
    param->parent = var;
    DeclInfo& pi = info(param);
    pi.state = DeclInfo::State::Resolved;
    pi.type = types.genericParam(param);
    pi.bases.push_back(iface);
    if (auto* entry = var->is<ParamDecl>() ? var->parent->as<FuncDecl>() : nullptr) {
        // After the entry's own generic parameters: Slang's order for an entry point's specialization
        // arguments.
        if (!entry->generics) entry->generics = m_context.make<GenericParamList>();
        std::vector<Decl*> params(entry->generics->params.begin(), entry->generics->params.end());
        params.push_back(param);
        entry->generics->params = m_context.copy(params);
        m_paramLists[param] = entry->generics;
    }
    return inBlock ? types.resource(declared->resource, pi.type) : pi.type;
}

}  // namespace facet::compiler::sema
