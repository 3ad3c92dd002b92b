// Access control across modules, as the Slang user guide ("Modules and Access Control") defines it:
//   - `public` declarations are visible everywhere; `internal` ones within their own module (all of its
//     files); `private` members within their type, its nested types and the extensions of that type.
//   - A declaration without a modifier is `internal`, except an interface's members and an enum's cases, which
//     take the visibility of their interface or enum.
//   - A legacy module, written without access modifiers, has everything `public`. Slang also makes a module
//     access-controlled when it has a `module` declaration or an `__include`; Facet (its shader library and
//     existing code) relies on such modules being importable without `public` everywhere, so here only a
//     modifier makes a module access-controlled. Code that compiles with Slang compiles the same here.
// Uses are checked where the checker records what an expression resolved to, at the expression.
#include "CheckerImpl.h"
#include "facet/compiler/ast/AstWalk.h"

namespace facet::compiler::sema {

namespace {

/// Declarations that access control applies to: members of a module, namespace or type, not the parameters,
/// generic parameters or module references that also have such a parent.
bool isAccessControlled(const Decl& decl) {
    if (decl.parent == nullptr || decl.is<NamespaceDecl>() || decl.is<ModuleReferenceDecl>() ||
        decl.is<GenericTypeParamDecl>() || decl.is<GenericValueParamDecl>() || decl.is<GenericConstraintDecl>() ||
        decl.is<ParamDecl>())
        return false;
    return decl.parent->is<ModuleDecl>() || decl.parent->is<NamespaceDecl>() || decl.parent->is<AggregateDecl>();
}

template <typename Visit>
void forEachContainedDecl(ContainerDecl& container, const Visit& visit) {
    for (Decl* member : container.members) {
        visit(member);
        if (auto* inner = member->as<ContainerDecl>()) forEachContainedDecl(*inner, visit);
    }
}

const char* accessWord(Access access) {
    switch (access) {
        case Access::Private: return "private";
        case Access::Internal: return "internal";
        case Access::Public: return "public";
    }
    return "";
}

}  // namespace

void Checker::noteModuleFiles(ModuleDecl& primary, const std::vector<ModuleDecl*>& files, Scope* root) {
    m_moduleOfRoot[root] = &primary;
    bool controlled = false;
    for (ModuleDecl* file : files) {
        m_primaryOf[file] = &primary;
        // Access modifiers are written on declarations of containers (the module, namespaces, structs,
        // interfaces, extensions, enums): only those are visited, not every expression of every body.
        forEachContainedDecl(*file, [&](Decl* decl) {
            int written = int(decl->modifiers.has(ModifierKind::Public)) + int(decl->modifiers.has(ModifierKind::Internal)) +
                          int(decl->modifiers.has(ModifierKind::Private));
            if (written == 0) return;
            controlled = true;
            if (written > 1) {
                error(DiagCode::InvalidAccessModifier, nameSpan(decl),
                      "'" + std::string(decl->name.text()) + "' has more than one access modifier");
                return;
            }
            if (!decl->modifiers.has(ModifierKind::Private)) return;
            if (decl->is<AggregateDecl>() && !decl->is<ExtensionDecl>())
                error(DiagCode::InvalidAccessModifier, nameSpan(decl),
                      "type '" + std::string(decl->name.text()) + "' cannot be private (a type definition is public or internal)");
            else if (decl->parent && decl->parent->is<InterfaceDecl>())
                error(DiagCode::InvalidAccessModifier, nameSpan(decl),
                      "interface requirement '" + std::string(decl->name.text()) + "' cannot be private");
        });
    }
    if (controlled) m_anyAccessControl = true;
    else m_legacyModules.insert(&primary);
}

ModuleDecl* Checker::moduleOfDecl(const Decl* decl) const {
    const Decl* top = decl;
    while (top->parent) top = top->parent;
    auto* file = top->as<ModuleDecl>();
    if (file == nullptr) return nullptr;
    auto found = m_primaryOf.find(file);
    return found == m_primaryOf.end() ? nullptr : found->second;
}

ModuleDecl* Checker::moduleOfScope(const Scope* at) const {
    for (const Scope* s = at; s; s = s->parent) {
        auto found = m_moduleOfRoot.find(s);
        if (found != m_moduleOfRoot.end()) return found->second;
    }
    return nullptr;
}

Access Checker::accessOf(const Decl* decl) const {
    if (decl->modifiers.has(ModifierKind::Public)) return Access::Public;
    if (decl->modifiers.has(ModifierKind::Internal)) return Access::Internal;
    if (decl->modifiers.has(ModifierKind::Private)) return Access::Private;
    if (decl->parent && (decl->parent->is<InterfaceDecl>() || decl->parent->is<EnumDecl>())) return accessOf(decl->parent);
    ModuleDecl* module = moduleOfDecl(decl);
    if (module == nullptr || m_legacyModules.count(module)) return Access::Public;
    return Access::Internal;
}

const Decl* Checker::privateOwner(const Decl* member) {
    Decl* parent = member->parent;
    if (auto* ext = parent ? parent->as<ExtensionDecl>() : nullptr) {
        // An extension's private members are the extended type's: its code and other extensions see them.
        Type* target = ext->checked ? ext->checked->type : nullptr;
        return target && target->decl ? target->decl : ext;
    }
    return parent && parent->is<AggregateDecl>() ? parent : nullptr;
}

bool Checker::isAccessible(const Decl* decl) {
    if (!m_anyAccessControl || !isAccessControlled(*decl)) return true;  // no modifier anywhere: all public
    Access access = accessOf(decl);
    if (access == Access::Public) return true;
    if (access == Access::Private) {
        if (const Decl* owner = privateOwner(decl)) {
            for (const Scope* s = scope; s; s = s->parent)
                if (s->selfType && s->selfType->decl == owner) return true;
            return false;
        }
        // A private declaration of a module or namespace: visible within the module.
    }
    ModuleDecl* from = moduleOfScope(scope);
    ModuleDecl* owner = moduleOfDecl(decl);
    return from == nullptr || owner == nullptr || from == owner || m_unrestricted.count(from);
}

void Checker::checkAccess(const Expr& at, Decl* decl) {
    if (isAccessible(decl) || !m_accessReported.insert({uint64_t(at.span.begin.raw), decl}).second) return;
    std::string name(decl->name.text());
    Access access = accessOf(decl);
    std::string message;
    if (access == Access::Private) {
        const Decl* owner = privateOwner(decl);
        message = "'" + name + "' is private to '" + std::string(owner ? owner->name.text() : "") +
                  "' and not accessible here";
    } else {
        ModuleDecl* owner = moduleOfDecl(decl);
        message = "'" + name + "' is " + accessWord(access) + " to module '" + moduleName(owner) +
                  "' and not accessible from another module (declare it 'public')";
    }
    error(DiagCode::NotAccessible, at, std::move(message)).note(nameSpan(decl), "declared here");
}

std::string Checker::moduleName(const ModuleDecl* module) const {
    if (module == nullptr) return "";
    for (Decl* m : module->members)
        if (auto* named = m->as<ModuleNameDecl>()) {
            std::string name(named->fileName);
            for (const Identifier& part : named->path) name += (name.empty() ? "" : ".") + std::string(part.text());
            return name;
        }
    if (const SourceFile* file = m_sources.fileOf(module->span.begin)) {
        std::string path = file->path;
        size_t slash = path.find_last_of("/\\");
        path = path.substr(slash == std::string::npos ? 0 : slash + 1);
        return path.ends_with(".slang") ? path.substr(0, path.size() - 6) : path;
    }
    return "";
}

void Checker::ResolvedSlot::operator=(Decl* decl) {
    expr->resolvedDecl = decl;
    // No module of the session writes an access modifier: everything is public (the common case, kept cheap).
    if (decl && checker->m_anyAccessControl) checker->checkAccess(*expr, decl);
}

}  // namespace facet::compiler::sema
