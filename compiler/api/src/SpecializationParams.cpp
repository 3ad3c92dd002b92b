#include "SpecializationParams.h"

#include "facet/compiler/passes/Specialize.h"

namespace facet::compiler::api {

using namespace ast;

namespace {

std::vector<const InterfaceDecl*> boundsOf(const Decl* param) {
    std::vector<const InterfaceDecl*> out;
    if (param->checked)
        for (const Type* b : param->checked->bases)
            if (b->kind == TypeKind::Interface) out.push_back(static_cast<const InterfaceDecl*>(b->decl));
    return out;
}

/// The synthesized parameter of an interface-typed global (its type, or its block's element, is a generic
/// parameter whose parent is the global itself).
const GenericTypeParamDecl* existentialParamOf(const VarDecl& var) {
    const Type* t = var.checked ? var.checked->type : nullptr;
    if (t && t->kind == TypeKind::Resource &&
        (t->resource == ResourceKind::ParameterBlock || t->resource == ResourceKind::ConstantBuffer))
        t = t->element;
    if (!t || t->kind != TypeKind::GenericParam || !t->decl || t->decl->parent != &var) return nullptr;
    return static_cast<const GenericTypeParamDecl*>(t->decl);
}

void collect(const ContainerDecl& container, std::vector<SpecializationParam>& out) {
    for (const Decl* member : container.members) {
        if (auto* ns = member->as<NamespaceDecl>()) {
            collect(*ns, out);
        } else if (auto* tp = member->as<GenericTypeParamDecl>()) {
            out.push_back({tp, tp, boundsOf(tp), false});
        } else if (auto* var = member->as<VarDecl>()) {
            if (const GenericTypeParamDecl* p = existentialParamOf(*var)) out.push_back({p, var, boundsOf(p), true});
        }
    }
}

SourceSpan nameSpanOf(const Decl* decl) { return {decl->name.loc, uint32_t(decl->name.text().size())}; }

const char* const kHowToSpecialize =
    "(facetc -specialize, ProgramRequest::args: the global parameters first, then each entry point's)";

/// E0423/E0422 for one argument of a parameter with `bounds`, described as `what` (located at `at`).
bool checkArgument(DiagnosticSink& diagnostics, const ir::Module& module, SemanticChecker& checker,
                   const std::vector<const InterfaceDecl*>& bounds, const GenericArg& arg, const std::string& what,
                   SourceSpan at) {
    const Type* t = arg.type;
    if (!t || t->kind == TypeKind::Interface || t->kind == TypeKind::GenericParam || t->kind == TypeKind::Associated ||
        t->kind == TypeKind::This || t->isError()) {
        diagnostics.report(DiagCode::SpecializationArgumentNotType, at,
                           what + " needs a concrete type as its specialization argument, not " +
                               (t ? "'" + typeName(const_cast<Type*>(t)) + "'" : "the value " + std::to_string(arg.value.value)));
        return false;
    }
    for (const InterfaceDecl* b : bounds)
        if (!conformsForSpecialization(module, checker, arg.type, b)) {
            diagnostics.report(DiagCode::SpecializationArgumentConformance, at,
                               "type '" + typeName(arg.type) + "' does not conform to '" + std::string(b->name.text()) +
                                   "': it cannot specialize " + what);
            return false;
        }
    return true;
}

std::string describeGlobal(const SpecializationParam& p) {
    return p.existential ? "shader parameter '" + p.name() + "' " + p.description() : p.description();
}

std::string describeEntryParam(const Decl* param) {
    std::string bound;
    if (param->checked)
        for (const Type* b : param->checked->bases) bound += (bound.empty() ? "" : ", ") + typeName(const_cast<Type*>(b));
    return "uniform parameter '" + std::string(param->parent->name.text()) + "' of interface type '" + bound + "'";
}

/// Where an interface sits inside `t` ("an array element", "field 'light' of 'Scene'"), or empty when none does.
std::string interfaceInside(SemanticChecker& checker, Type* t, std::string& iface, uint32_t depth = 0) {
    if (!t || depth > 32) return {};
    switch (t->kind) {
        case TypeKind::Interface:
            iface = typeName(t);
            return "itself";
        case TypeKind::Array: {
            std::string where = interfaceInside(checker, t->element, iface, depth + 1);
            return where == "itself" ? "an array element" : where;
        }
        case TypeKind::Resource: {
            // A structured buffer of an interface is dynamic data, not a specialization parameter: left to
            // the layout of interface-typed values.
            if (t->resource != ResourceKind::ParameterBlock && t->resource != ResourceKind::ConstantBuffer) return {};
            std::string where = interfaceInside(checker, t->element, iface, depth + 1);
            return where == "itself" ? "the element of '" + typeName(t) + "'" : where;
        }
        case TypeKind::Struct:
            for (const FieldInfo& f : checker.fieldsOf(t)) {
                std::string where = interfaceInside(checker, f.type, iface, depth + 1);
                if (!where.empty())
                    return where == "itself" ? "field '" + std::string(f.name) + "' of '" + typeName(t) + "'" : where;
            }
            return {};
        default: return {};
    }
}

bool reportInside(DiagnosticSink& diagnostics, SemanticChecker& checker, const VarDeclBase& var, const char* what) {
    Type* t = var.checked ? var.checked->type : nullptr;
    std::string iface;
    std::string where = interfaceInside(checker, t, iface);
    if (where.empty()) return false;
    diagnostics.report(DiagCode::NotAvailableYet, nameSpanOf(&var),
                       std::string(what) + " '" + std::string(var.name.text()) + "' holds interface type '" + iface +
                           "' in " + (where == "itself" ? "a cbuffer" : where) +
                           ": only a shader parameter of the interface type itself, or a ParameterBlock / "
                           "ConstantBuffer of it, is a specialization parameter so far");
    return true;
}

bool reportInsideContainer(DiagnosticSink& diagnostics, SemanticChecker& checker, const ContainerDecl& container) {
    bool reported = false;
    for (const Decl* member : container.members) {
        if (auto* ns = member->as<NamespaceDecl>()) {
            reported |= reportInsideContainer(diagnostics, checker, *ns);
        } else if (auto* cb = member->as<CBufferDecl>()) {
            for (const Decl* field : cb->members)
                if (auto* var = field->as<VarDecl>()) reported |= reportInside(diagnostics, checker, *var, "cbuffer member");
        } else if (auto* var = member->as<VarDecl>()) {
            const ModifierSet& m = var->modifiers;
            if (m.has(ModifierKind::Static) || m.has(ModifierKind::Groupshared) || m.has(ModifierKind::Const) ||
                var->syntax != VarSyntax::Typed)
                continue;
            reported |= reportInside(diagnostics, checker, *var, "shader parameter");
        }
    }
    return reported;
}

}  // namespace

bool reportInterfacesInsideParameters(DiagnosticSink& diagnostics, SemanticChecker& checker,
                                      const std::vector<ModuleDecl*>& files, const std::vector<EntryPointRef>& entries) {
    bool reported = false;
    for (const ModuleDecl* file : files) reported |= reportInsideContainer(diagnostics, checker, *file);
    for (const EntryPointRef& e : entries)
        if (e.decl)
            for (const ParamDecl* p : e.decl->params) {
                const Type* t = p->checked ? p->checked->type : nullptr;
                const bool resource = t && t->kind == TypeKind::Resource;
                if (p->modifiers.has(ModifierKind::Uniform) || resource)
                    reported |= reportInside(diagnostics, checker, *p, "uniform parameter");
            }
    return reported;
}

bool reportUnspecialized(DiagnosticSink& diagnostics, const std::vector<SpecializationParam>& globals,
                         const std::vector<EntryPointRef>& entries) {
    bool reported = false;
    for (const SpecializationParam& p : globals) {
        diagnostics.report(DiagCode::UnspecializedParameter, nameSpanOf(p.declaredBy),
                           describeGlobal(p) + " is a specialization parameter, and the program gives it no type " +
                               kHowToSpecialize);
        reported = true;
    }
    for (const EntryPointRef& e : entries)
        if (e.decl && e.decl->generics)
            for (const Decl* param : e.decl->generics->params)
                if (isExistentialEntryParam(param)) {
                    diagnostics.report(DiagCode::UnspecializedParameter, nameSpanOf(param->parent),
                                       describeEntryParam(param) + " of entry point '" + e.name +
                                           "' is a specialization parameter, and the program gives it no type " +
                                           kHowToSpecialize);
                    reported = true;
                }
    return reported;
}

bool bindGlobalArguments(DiagnosticSink& diagnostics, const ir::Module& module, SemanticChecker& checker,
                         const std::vector<SpecializationParam>& globals, const std::vector<GenericArg>& args,
                         Substitution& out) {
    bool ok = true;
    for (size_t i = 0; i < globals.size() && i < args.size(); ++i) {
        const SpecializationParam& p = globals[i];
        if (!checkArgument(diagnostics, module, checker, p.bounds, args[i], describeGlobal(p), nameSpanOf(p.declaredBy))) {
            ok = false;
            continue;
        }
        out.map.push_back({p.param, args[i]});
    }
    return ok;
}

bool checkExistentialEntryArguments(DiagnosticSink& diagnostics, const ir::Module& module, SemanticChecker& checker,
                                    const FuncDecl& entry, const std::vector<GenericArg>& args) {
    if (!entry.generics) return true;
    bool ok = true;
    for (size_t i = 0; i < entry.generics->params.size() && i < args.size(); ++i) {
        const Decl* param = entry.generics->params[i];
        if (!isExistentialEntryParam(param)) continue;
        std::vector<const InterfaceDecl*> bounds;
        if (param->checked)
            for (const Type* b : param->checked->bases)
                if (b->kind == TypeKind::Interface) bounds.push_back(static_cast<const InterfaceDecl*>(b->decl));
        ok &= checkArgument(diagnostics, module, checker, bounds, args[i], describeEntryParam(param),
                            nameSpanOf(param->parent));
    }
    return ok;
}

std::vector<SpecializationParamInfo> describeSpecializationParams(const std::vector<SpecializationParam>& globals,
                                                                  const std::vector<EntryPointRef>& entries,
                                                                  const std::vector<SpecializationArg>& args,
                                                                  bool withEntryGenerics) {
    std::vector<SpecializationParamInfo> out;
    size_t next = 0;
    auto argumentAt = [&](size_t i) { return i < args.size() && !args[i].isValue ? args[i].type.name() : std::string(); };
    for (const SpecializationParam& p : globals) {
        SpecializationParamInfo info;
        info.name = p.name();
        info.isTypeParam = !p.existential;
        for (const InterfaceDecl* b : p.bounds) info.interfaces.push_back(std::string(b->name.text()));
        info.argument = argumentAt(next++);
        out.push_back(std::move(info));
    }
    for (size_t e = 0; e < entries.size(); ++e) {
        const FuncDecl* f = entries[e].decl;
        for (size_t i = 0; f && f->generics && i < f->generics->params.size(); ++i, ++next) {
            const Decl* param = f->generics->params[i];
            if (!isExistentialEntryParam(param)) {
                if (!withEntryGenerics) continue;
                SpecializationParamInfo info;
                info.name = std::string(param->name.text());
                info.isTypeParam = true;
                for (const InterfaceDecl* b : boundsOf(param)) info.interfaces.push_back(std::string(b->name.text()));
                info.entryPoint = int(e);
                info.argument = argumentAt(next);
                out.push_back(std::move(info));
                continue;
            }
            SpecializationParamInfo info;
            info.name = std::string(param->parent->name.text());
            for (const InterfaceDecl* b : boundsOf(param)) info.interfaces.push_back(std::string(b->name.text()));
            info.entryPoint = int(e);
            info.argument = argumentAt(next);
            out.push_back(std::move(info));
        }
    }
    return out;
}

bool isUnspecializedExistential(const Type* t) {
    if (t && t->kind == TypeKind::Resource &&
        (t->resource == ResourceKind::ParameterBlock || t->resource == ResourceKind::ConstantBuffer))
        t = t->element;
    return t && t->kind == TypeKind::GenericParam && t->decl && t->decl->parent &&
           (t->decl->parent->is<VarDecl>() || t->decl->parent->is<ParamDecl>());
}

std::string SpecializationParam::description() const {
    std::string bound;
    for (const InterfaceDecl* b : bounds) bound += (bound.empty() ? "" : ", ") + std::string(b->name.text());
    if (existential) return "of interface type '" + bound + "'";
    return "'type_param " + name() + (bound.empty() ? "" : " : " + bound) + "'";
}

std::vector<SpecializationParam> globalSpecializationParams(const std::vector<ModuleDecl*>& files) {
    std::vector<SpecializationParam> out;
    for (const ModuleDecl* file : files) collect(*file, out);
    return out;
}

bool isExistentialEntryParam(const Decl* param) { return param && param->parent && param->parent->is<ParamDecl>(); }

}  // namespace facet::compiler::api
