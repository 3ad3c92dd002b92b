// The checker's passes over a module, its scopes and diagnostics.
//   1. collect: every declaration is entered in the scope it is visible in (aggregates, generics and
//      functions get scopes of their own), so uses may precede declarations (Slang's rule, unlike C's).
//   2. extensions: each extension's target is resolved and the extension attached to it, so that member
//      lookup and conformance tests see what extensions add before anything else is checked.
//   3. check: every declaration's header (types, signatures, bases) is resolved, lazily and in its own scope
//      where one declaration needs another's, then bodies are checked.
//   4. conformance: every struct and extension is checked against the interfaces it claims.
// A module's files (`__include`) and its imports are in Modules.cpp.
#include <algorithm>

#include "CheckerImpl.h"

namespace facet::compiler {

SemanticChecker::SemanticChecker(ast::AstContext& context, const SourceManager& sources, DiagnosticSink& diagnostics)
    : m_impl(std::make_unique<sema::Checker>(context, sources, diagnostics)) {}
SemanticChecker::~SemanticChecker() = default;
void SemanticChecker::checkModule(ast::ModuleDecl& module) { m_impl->checkModule(module); }
void SemanticChecker::setModuleLoader(ModuleLoader loader) { m_impl->loader = std::move(loader); }
void SemanticChecker::ignoreAccessIn(const ast::ModuleDecl& module) { m_impl->ignoreAccessIn(module); }
void SemanticChecker::setModuleLocator(ModuleLocator locator) { m_impl->locator = std::move(locator); }
void SemanticChecker::setIncludeLoader(IncludeLoader loader) { m_impl->includeLoader = std::move(loader); }
ast::TypeContext& SemanticChecker::types() { return m_impl->types; }
const std::vector<ast::GenericArg>& SemanticChecker::genericArguments(const ast::CallExpr* call) const {
    static const std::vector<ast::GenericArg> none;
    auto it = m_impl->callGenericArgs.find(call);
    return it == m_impl->callGenericArgs.end() ? none : it->second;
}
const sema::Intrinsic* SemanticChecker::resolvedIntrinsic(const ast::CallExpr* call) const {
    auto it = m_impl->callIntrinsics.find(call);
    return it == m_impl->callIntrinsics.end() ? nullptr : it->second;
}
ast::Expr* SemanticChecker::reinterpretExpansion(const ast::CallExpr* call) const {
    auto it = m_impl->reinterpretExpansions.find(call);
    return it == m_impl->reinterpretExpansions.end() ? nullptr : it->second;
}

const ast::CallExpr* SemanticChecker::operatorCall(const ast::Expr* expr) const {
    auto it = m_impl->operatorCalls.find(expr);
    return it == m_impl->operatorCalls.end() ? nullptr : it->second;
}
sema::CoreMethod SemanticChecker::coreMethod(const ast::CallExpr* call) const {
    auto it = m_impl->coreMethodCalls.find(call);
    return it == m_impl->coreMethodCalls.end() ? sema::CoreMethod::None : it->second;
}
bool SemanticChecker::isDefaultInitializable(ast::Type* type) {
    return (m_impl->coreSetOf(type) & sema::coreBit(sema::CoreInterface::IDefaultInitializable)) != 0;
}
ast::Decl* SemanticChecker::resolvedDecl(const ast::Expr* expr) const {
    return expr->resolvedDecl;
}

}  // namespace facet::compiler

namespace facet::compiler::sema {

Checker::Checker(AstContext& context, const SourceManager& sources, DiagnosticSink& diagnostics)
    : m_context(context), m_sources(sources), m_diagnostics(diagnostics) {}

DeclInfo& Checker::info(Decl* decl) {
    if (decl->checked == nullptr) {
        m_infos.emplace_back();
        decl->checked = &m_infos.back();
    }
    return *decl->checked;
}

Scope* Checker::pushScope(Type* selfType) {
    m_scopes.emplace_back();
    Scope* s = &m_scopes.back();
    s->parent = scope;
    s->selfType = selfType;
    scope = s;
    return s;
}

void Checker::popScope() { scope = scope->parent; }

Diagnostic& Checker::error(DiagCode code, SourceSpan span, std::string message) {
    if (span.length == 0) span.length = 1;
    return m_diagnostics.report(code, span, std::move(message));
}

Diagnostic& Checker::error(DiagCode code, const Node& at, std::string message) {
    return error(code, at.span, std::move(message));
}

void Checker::declare(Scope* target, Decl* decl) {
    if (decl->name.empty()) return;
    // Functions overload, namespaces reopen, and a forward declaration may precede its definition; any other
    // second declaration of a name in one scope is an error (diagnosed at the second, noting the first).
    std::vector<Decl*>& previous = target->names[decl->name.text()];
    // A name's declarations are all callables, all namespaces, or one aggregate with its forward declarations
    // (anything else was diagnosed and not added): the first one says whether another callable or namespace
    // may join, without comparing with each (thousands of overloads stay linear).
    if (!previous.empty() && ((previous[0]->is<CallableDecl>() && decl->is<CallableDecl>()) ||
                              (previous[0]->is<NamespaceDecl>() && decl->is<NamespaceDecl>()))) {
        previous.push_back(decl);
        return;
    }
    for (Decl* prev : previous) {
        bool overload = prev->is<CallableDecl>() && decl->is<CallableDecl>();
        bool reopen = prev->is<NamespaceDecl>() && decl->is<NamespaceDecl>();
        auto* pa = prev->as<AggregateDecl>();
        auto* da = decl->as<AggregateDecl>();
        bool forward = pa && da && pa->kind == da->kind && (!pa->hasBody || !da->hasBody);
        if (overload || reopen || forward) continue;
        error(DiagCode::Redefinition, nameSpan(decl), "redefinition of '" + std::string(decl->name.text()) + "'")
            .note(nameSpan(prev), "previous declaration is here");
        return;
    }
    previous.push_back(decl);
}

Type* Checker::selfTypeOf(AggregateDecl* decl) {
    // Once the header is resolved, its type is this one (asked for at every extension match and member lookup).
    if (decl->checked && decl->checked->state == DeclInfo::State::Resolved && decl->checked->type &&
        !decl->is<ExtensionDecl>())
        return decl->checked->type;
    if (auto* iface = decl->as<InterfaceDecl>()) return types.thisType(iface);
    if (decl->is<EnumDecl>()) return types.declType(TypeKind::Enum, decl);
    if (decl->is<ExtensionDecl>()) return nullptr;  // known once the target is resolved
    std::vector<GenericArg> args;
    if (decl->generics)
        for (Decl* p : decl->generics->params) {
            GenericArg a;
            if (auto* tp = p->as<GenericTypeParamDecl>()) a.type = types.genericParam(tp);
            else a.value = IntVal::ofParam(p->as<GenericValueParamDecl>());
            args.push_back(a);
        }
    return types.declType(TypeKind::Struct, decl, std::move(args));
}

void Checker::collectGenerics(GenericParamList* generics, Scope* target) {
    if (generics == nullptr) return;
    for (Decl* p : generics->params) {
        declare(target, p);
        info(p).headerScope = target;
        m_paramLists[p] = generics;
    }
    for (GenericConstraintDecl* c : generics->constraints) {
        info(c).headerScope = target;
        m_paramLists[c] = generics;
    }
}

void Checker::collect(ContainerDecl* container, Scope* target) {
    info(container).bodyScope = target;
    for (Decl* m : container->members) {
        info(m).headerScope = target;
        if (auto* cb = m->as<CBufferDecl>()) {
            // cbuffer fields are globals of the enclosing scope: its members are collected into that scope.
            collect(cb, target);
            info(container).bodyScope = target;
            continue;
        }
        if (!m->is<ExtensionDecl>() && !m->is<ModuleReferenceDecl>()) declare(target, m);
        ScopeGuard guard(*this, target);
        if (auto* agg = m->as<AggregateDecl>()) {
            if (agg->generics) collectGenerics(agg->generics, pushScope());
            Scope* body = pushScope(selfTypeOf(agg));
            if (auto* ext = agg->as<ExtensionDecl>()) m_allExtensions.push_back(ext);
            // A default body of a requirement; the methods of `extension IFoo` count once its target is
            // known (attachExtensions): extensions of structs add members of their own, not defaults.
            if (agg->is<InterfaceDecl>())
                for (Decl* d : agg->members)
                    if (auto* fn = d->as<FuncDecl>(); fn && fn->body) m_hasDefaultBodies = true;
            if (agg->is<StructDecl>() || agg->is<ExtensionDecl>()) m_aggregates.push_back(agg);
            collect(agg, body);
            if (auto* e = agg->as<EnumDecl>(); e && !e->isClass)
                for (Decl* c : e->members) declare(target, c);  // unscoped cases are visible outside
        } else if (auto* ns = m->as<NamespaceDecl>()) {
            Scope*& shared = m_namespaceScopes[{target, ns->name.text()}];
            if (shared == nullptr) shared = pushScope();
            collect(ns, shared);
        } else if (auto* u = m->as<UsingDecl>()) {
            target->usings.push_back(u);
        } else if (auto* fn = m->as<CallableDecl>()) {
            Scope* s = target;
            if (fn->generics) collectGenerics(fn->generics, s = pushScope());
            info(fn).bodyScope = s;
        } else if (auto* alias = m->as<TypeAliasDecl>(); alias && alias->generics) {
            Scope* s = pushScope();
            collectGenerics(alias->generics, s);
            info(alias).bodyScope = s;
        }
    }
}

Scope* Checker::scopeOf(const Decl* decl) {
    return decl->checked && decl->checked->headerScope ? decl->checked->headerScope : scope;
}

void Checker::checkModule(ModuleDecl& module) {
    if (m_moduleRoots.count(&module)) return;  // already checked (imported twice, or checked directly)
    // The side tables grow with the AST; sized up front they do not rehash (measurable on large modules).
    m_moduleRoots[&module] = nullptr;  // an include cycle back to this file is not checked again
    m_modules[&module].checking = true;  // an import of it from what it imports is a cycle
    std::vector<ModuleDecl*> files = moduleFiles(module);
    scope = importScope(module, files);
    Scope* root = pushScope();
    m_modules[&module].checking = false;
    m_modules[&module].root = root;
    noteModuleFiles(module, files, root);
    size_t firstExtension = m_allExtensions.size();
    size_t firstAggregate = m_aggregates.size();
    // The files of one module share one scope: a part sees the primary file's declarations and vice versa.
    for (ModuleDecl* file : files) {
        m_moduleRoots[file] = root;
        collect(file, root);
    }
    // Extensions first: later lookups must see what they add.
    attachExtensions(firstExtension);
    for (ModuleDecl* file : files)
        for (Decl* m : file->members) checkDecl(m);
    for (size_t a = firstAggregate; a < m_aggregates.size(); ++a) checkConformances(m_aggregates[a]);
}

void Checker::attachExtensions(size_t first) {
    m_defaultMembers.clear();  // new extensions may add conformances to types seen before
    for (size_t e = first; e < m_allExtensions.size(); ++e) {
        ExtensionDecl* ext = m_allExtensions[e];
        ScopeGuard guard(*this, info(ext).bodyScope->parent);
        Type* target = ext->targetType ? resolveType(ext->targetType) : types.errorType();
        if (target->kind == TypeKind::Struct || target->kind == TypeKind::Interface || target->kind == TypeKind::This) {
            m_extensions[target->decl].push_back(ext);
            if (target->kind != TypeKind::Struct && !ext->members.empty()) m_hasDefaultBodies = true;
            // Inside `extension IFoo`, `this` is the conforming type, as inside the interface itself.
            info(ext).bodyScope->selfType = target->kind == TypeKind::Interface
                                              ? types.thisType(static_cast<InterfaceDecl*>(target->decl))
                                              : target;
            info(ext).type = info(ext).bodyScope->selfType;
        } else if (target->kind == TypeKind::Scalar || target->kind == TypeKind::Vector || target->kind == TypeKind::Matrix ||
                   (target->kind == TypeKind::GenericParam && ext->generics &&
                    std::find(ext->generics->params.begin(), ext->generics->params.end(), target->decl) != ext->generics->params.end())) {
            // `extension int : IFoo`, `extension<let N : int> vector<float, N>`, and the blanket
            // `extension<T : IFoo> T`: found by extensionsFor, which matches the target against each type.
            (target->kind == TypeKind::GenericParam ? m_blanketExtensions : m_builtinExtensions).push_back(ext);
            info(ext).bodyScope->selfType = target;
            info(ext).type = target;
        } else {
            if (!target->isError())
                error(DiagCode::InvalidExtensionTarget, *ext->targetType,
                      "cannot extend '" + typeName(target) +
                          "': only structs, interfaces, builtin scalar, vector and matrix types, and a generic parameter of the extension (a blanket extension) can be extended");
            info(ext).bodyScope->selfType = types.errorType();
            info(ext).type = types.errorType();
        }
    }
}

}  // namespace facet::compiler::sema
