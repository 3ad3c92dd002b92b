// Name lookup through scopes, member lookup (fields, methods, nested types, members added by extensions,
// requirements seen through interface bounds and associated types), and what a type conforms to.
#include <algorithm>

#include "CheckerImpl.h"

namespace facet::compiler::sema {

namespace {

void addNamed(const ContainerDecl* container, std::string_view name, std::vector<Decl*>& out) {
    for (Decl* m : container->members) {
        if (m->name.text() == name) out.push_back(m);
        // The cases of an unscoped enum are members of its container too (`Outer::M2`, `ns::Red`).
        if (auto* e = m->as<EnumDecl>(); e && !e->isClass)
            for (Decl* c : e->members)
                if (c->name.text() == name) out.push_back(c);
        // cbuffer fields are members of the container holding the cbuffer.
        if (auto* cb = m->as<CBufferDecl>())
            for (Decl* f : cb->members)
                if (f->name.text() == name) out.push_back(f);
    }
}

}  // namespace

Found Checker::lookupName(std::string_view name) {
    Found found;
    for (Scope* s = scope; s; s = s->parent) {
        if (s->selfType && !s->selfType->isError()) {
            found = lookupMember(s->selfType, name);
            if (!found.decls.empty()) return found;
            found = Found{};
        }
        if (auto named = s->names.find(name); named != s->names.end()) found.decls = named->second;
        if (!found.decls.empty()) {
            // Imported names come from several modules: keep source order so diagnostics are stable.
            std::sort(found.decls.begin(), found.decls.end(),
                      [](const Decl* a, const Decl* b) { return a->span.begin.raw < b->span.begin.raw; });
            // `struct S;` then `struct S { ... }`: the definition stands for both.
            bool hasDefinition = false;
            for (Decl* d : found.decls)
                if (auto* a = d->as<AggregateDecl>(); a && a->hasBody) hasDefinition = true;
            if (hasDefinition)
                std::erase_if(found.decls, [](Decl* d) {
                    auto* a = d->as<AggregateDecl>();
                    return a && !a->hasBody;
                });
            return found;
        }
        if (!s->usings.empty() && !m_resolvingUsing) {
            found = lookupThroughUsings(s, name);
            if (!found.decls.empty()) return found;
            found = Found{};
        }
    }
    // The core module's interfaces are behind every scope: a module's own `IComparable` shadows them.
    if (InterfaceDecl* core = coreDeclNamed(name)) {
        found.decls.push_back(core);
        return found;
    }
    found.builtinType = builtinTypeNamed(types, name);
    if (found.builtinType == nullptr) found.intrinsic = findIntrinsic(name);
    return found;
}

Found Checker::lookupThroughUsings(Scope* at, std::string_view name) {
    Found out;
    // Each `using` is resolved once (its namespace does not depend on where a name is looked up), and a
    // namespace named by several usings is searched once: a file included many times repeats its usings, and
    // searching each for every name was quadratic (found by the fuzzer).
    std::vector<Type*> namespaces;
    for (UsingDecl* u : at->usings) {
        DeclInfo& di = info(u);
        if (di.state != DeclInfo::State::Resolved) {
            di.state = DeclInfo::State::Resolved;
            // The namespace the path names, looked up from the scope of the `using` (without usings).
            ScopeGuard guard(*this, at);
            m_resolvingUsing = true;
            Type* ns = nullptr;
            for (const Identifier& part : u->path) {
                Found f = ns ? lookupMember(ns, part.text()) : lookupName(part.text());
                ns = nullptr;
                for (Decl* d : f.decls)
                    if (d->is<NamespaceDecl>()) ns = types.namespaceType(d);
                if (ns == nullptr) break;
            }
            m_resolvingUsing = false;
            di.type = ns;  // null: a `using` of something else, or of nothing: ignored
        }
        if (di.type && std::find(namespaces.begin(), namespaces.end(), di.type) == namespaces.end())
            namespaces.push_back(di.type);
    }
    for (Type* ns : namespaces) {
        Found f = lookupMember(ns, name);
        out.decls.insert(out.decls.end(), f.decls.begin(), f.decls.end());
    }
    return out;
}

void Checker::interfaceClosure(InterfaceDecl* iface, std::vector<InterfaceDecl*>& out) {
    if (std::find(out.begin(), out.end(), iface) != out.end()) return;
    out.push_back(iface);
    resolveHeader(iface);
    for (Type* base : info(iface).bases)
        if (base->kind == TypeKind::Interface) interfaceClosure(static_cast<InterfaceDecl*>(base->decl), out);
    // `extension IBxDF : IAcceptQuadLight {}` makes IAcceptQuadLight a base of IBxDF for everyone.
    for (ExtensionDecl* ext : extensionsOf(iface)) {
        resolveHeader(ext);
        for (Type* base : info(ext).bases)
            if (base->kind == TypeKind::Interface) interfaceClosure(static_cast<InterfaceDecl*>(base->decl), out);
    }
}

void Checker::addInterfaceArgs(Type* iface, Substitution& subst, uint32_t depth) {
    if (iface == nullptr || iface->kind != TypeKind::Interface || depth > kMaxBaseDepth) return;
    auto* decl = static_cast<InterfaceDecl*>(iface->decl);
    if (decl->generics && !iface->args.empty()) {
        for (uint32_t i = 0; i < decl->generics->params.size() && i < iface->args.size(); ++i)
            if (!subst.find(decl->generics->params[i])) subst.map.push_back({decl->generics->params[i], iface->args[i]});
    }
    resolveHeader(decl);
    for (Type* base : info(decl).bases)
        if (base->kind == TypeKind::Interface && !base->args.empty())
            addInterfaceArgs(types.substitute(base, subst), subst, depth + 1);
}

void Checker::addBoundArgs(Type* type, Substitution& subst) {
    std::vector<Type*> bases;
    if (type->kind == TypeKind::GenericParam || type->kind == TypeKind::Associated) {
        resolveHeader(type->decl);
        bases = info(type->decl).bases;
        addConstraintBounds(type, bases);
    } else if (type->kind == TypeKind::Interface) {
        bases.push_back(type);
    }
    if (type->kind == TypeKind::Associated && type->base) {
        // `C.Enumerator : IEnumerator<T>` with C : IEnumerable<int>: the bound's T is what C's bound says.
        Substitution outer;
        addBoundArgs(type->base, outer);
        outer.thisType = type->base;
        for (Type* b : bases) addInterfaceArgs(types.substitute(b, outer), subst);
        return;
    }
    for (Type* b : bases) addInterfaceArgs(b, subst);
}

void Checker::conformances(Type* type, std::vector<InterfaceDecl*>& out) {
    std::vector<Type*> bases;
    switch (type->kind) {
        case TypeKind::Struct: {
            resolveHeader(type->decl);
            bases = info(type->decl).bases;
            for (const AppliedExtension& a : extensionsFor(type)) {
                resolveHeader(a.ext);
                bases.insert(bases.end(), info(a.ext).bases.begin(), info(a.ext).bases.end());
            }
            // A struct inheriting from a struct conforms to what its base conforms to (a cycle of struct
            // bases, already an error, stops at a depth limit).
            if (m_baseDepth < kMaxBaseDepth) {
                ++m_baseDepth;
                for (size_t i = 0; i < bases.size(); ++i)
                    if (bases[i]->kind == TypeKind::Struct && bases[i]->decl != type->decl) conformances(bases[i], out);
                --m_baseDepth;
            }
            break;
        }
        case TypeKind::Interface:
        case TypeKind::This: interfaceClosure(static_cast<InterfaceDecl*>(type->decl), out); return;
        case TypeKind::GenericParam:
        case TypeKind::Associated:
            resolveHeader(type->decl);
            bases = info(type->decl).bases;
            addConstraintBounds(type, bases);
            if (!m_blanketExtensions.empty()) {
                // First the bounds (a blanket extension's own bound is checked against them), then what
                // blanket extensions add.
                for (Type* b : bases)
                    if (b->kind == TypeKind::Interface) interfaceClosure(static_cast<InterfaceDecl*>(b->decl), out);
                bases.clear();
                for (const AppliedExtension& a : extensionsFor(type)) {
                    resolveHeader(a.ext);
                    bases.insert(bases.end(), info(a.ext).bases.begin(), info(a.ext).bases.end());
                }
            }
            break;
        case TypeKind::Scalar:
        case TypeKind::Vector:
        case TypeKind::Matrix:
            // The core module's conformances of builtin scalars, vectors and matrices, then what extensions add.
            addBuiltinConformances(type, out);
            for (const AppliedExtension& a : extensionsFor(type)) {
                resolveHeader(a.ext);
                bases.insert(bases.end(), info(a.ext).bases.begin(), info(a.ext).bases.end());
            }
            break;
        default: return;
    }
    for (Type* b : bases)
        if (b->kind == TypeKind::Interface) interfaceClosure(static_cast<InterfaceDecl*>(b->decl), out);
}

bool Checker::hasErrorBound(Type* type) {
    std::vector<Type*> bases;
    if (type->kind == TypeKind::GenericParam || type->kind == TypeKind::Associated) {
        resolveHeader(type->decl);
        bases = info(type->decl).bases;
        addConstraintBounds(type, bases);
    } else if (type->kind == TypeKind::Struct) {
        resolveHeader(type->decl);
        bases = info(type->decl).bases;
        for (ExtensionDecl* ext : extensionsOf(type->decl)) {
            resolveHeader(ext);
            bases.insert(bases.end(), info(ext).bases.begin(), info(ext).bases.end());
        }
    } else if (type->kind == TypeKind::Interface || type->kind == TypeKind::This) {
        resolveHeader(type->decl);
        bases = info(type->decl).bases;
    }
    for (Type* b : bases)
        if (b->isError()) return true;
    return false;
}

bool Checker::conformsTo(Type* type, InterfaceDecl* iface) {
    if (type->isError() || hasErrorBound(type)) return true;
    std::vector<InterfaceDecl*> all;
    conformances(type, all);
    return std::find(all.begin(), all.end(), iface) != all.end();
}

Found Checker::lookupMember(Type* type, std::string_view name) {
    Found found;
    switch (type->kind) {
        case TypeKind::TypeOf: return lookupMember(type->element, name);
        case TypeKind::Resource:
            if (isBlockResource(type->resource) && type->element) return lookupMember(type->element, name);
            return found;
        case TypeKind::Struct: {
            auto* decl = static_cast<StructDecl*>(type->decl);
            addNamed(decl, name, found.decls);
            if (decl->generics) {
                std::vector<GenericArg> args = type->args;
                found.subst = genericSubst(decl->generics, args);
            }
            for (const AppliedExtension& a : extensionsFor(type)) {
                addNamed(a.ext, name, found.decls);
                addExtensionArgs(a, found.subst);  // `extension<T : IFoo> Holder<T>`: its T is this type's
            }
            found.subst.thisType = type;
            if (found.decls.empty() && m_baseDepth < kMaxBaseDepth) {
                // Members inherited from a base struct; interface bases add requirements, not members.
                resolveHeader(decl);
                ++m_baseDepth;
                for (Type* base : info(decl).bases)
                    if (base->kind == TypeKind::Struct && base->decl != decl) {
                        Found inherited = lookupMember(base, name);
                        if (!inherited.decls.empty()) {
                            --m_baseDepth;
                            return inherited;
                        }
                    }
                --m_baseDepth;
            }
            if (found.decls.empty() && !name.empty() && m_hasDefaultBodies) addDefaultImplementations(type, name, found);
            return found;
        }
        case TypeKind::Enum:
            addNamed(static_cast<EnumDecl*>(type->decl), name, found.decls);
            return found;
        case TypeKind::Namespace: {
            // Every `namespace X { }` block with this name in the same scope contributes members.
            Scope* outer = scopeOf(type->decl);
            if (auto named = outer->names.find(type->decl->name.text()); named != outer->names.end())
                for (Decl* d : named->second)
                    if (auto* ns = d->as<NamespaceDecl>()) addNamed(ns, name, found.decls);
            return found;
        }
        case TypeKind::Interface:
        case TypeKind::This:
        case TypeKind::GenericParam:
        case TypeKind::Associated: {
            // Requirements of every interface the type is known to conform to, seen with This = the type.
            std::vector<InterfaceDecl*> ifaces;
            conformances(type, ifaces);
            for (InterfaceDecl* i : ifaces) {
                addNamed(i, name, found.decls);
                for (ExtensionDecl* ext : extensionsOf(i)) addNamed(ext, name, found.decls);
            }
            found.subst.thisType = type;
            addBoundArgs(type, found.subst);
            if (type->kind != TypeKind::Interface && !m_blanketExtensions.empty())
                for (const AppliedExtension& a : extensionsFor(type)) {
                    addNamed(a.ext, name, found.decls);
                    addExtensionArgs(a, found.subst);
                }
            return found;
        }
        case TypeKind::Scalar:
        case TypeKind::Vector:
        case TypeKind::Matrix:
            // Members that extensions of builtin types add (`extension int`, `extension<let N : int>
            // vector<float, N>`, blanket extensions).
            for (const AppliedExtension& a : extensionsFor(type)) {
                addNamed(a.ext, name, found.decls);
                addExtensionArgs(a, found.subst);
            }
            found.subst.thisType = type;
            return found;
        default: return found;
    }
}

void Checker::addDefaultImplementations(Type* type, std::string_view name, Found& found) {
    // Requirements with a body (`int getVal() { return 0; }`) of the interfaces the struct conforms to are
    // its members unless it declares its own (Slang's default implementations).
    // What the type's interfaces offer is the same for every name: gathered once per type (lookups inside a
    // struct's methods ask for every identifier), except while a blanket extension's applicability is being
    // decided, when the conformances seen are incomplete.
    auto cached = m_defaultMembers.find(type);
    std::vector<Decl*> computed;
    if (cached == m_defaultMembers.end()) {
        std::vector<InterfaceDecl*> ifaces;
        conformances(type, ifaces);
        for (InterfaceDecl* i : ifaces) {
            for (Decl* m : i->members)
                if (auto* fn = m->as<FuncDecl>(); fn && fn->body) computed.push_back(m);
            // and the methods extensions of the interface add (`extension IFoo { int helper() { ... } }`)
            for (ExtensionDecl* ext : extensionsOf(i))
                for (Decl* m : ext->members) computed.push_back(m);
        }
        if (m_applying.empty()) cached = m_defaultMembers.emplace(type, std::move(computed)).first;
    }
    const std::vector<Decl*>& members = cached != m_defaultMembers.end() ? cached->second : computed;
    for (Decl* m : members)
        if (m->name.text() == name) found.decls.push_back(m);
    if (found.decls.empty()) return;
    resolveHeader(type->decl);
    for (Type* b : info(type->decl).bases) addInterfaceArgs(b, found.subst);
    for (const AppliedExtension& a : extensionsFor(type))
        for (Type* b : info(a.ext).bases) addInterfaceArgs(b, found.subst);
}

Type* Checker::substitute(Type* type, const Substitution& subst) {
    return normalize(types.substitute(type, subst));
}

Type* Checker::normalize(Type* type) {
    if (type == nullptr) return nullptr;
    switch (type->kind) {
        case TypeKind::Associated: {
            Type* base = normalize(type->base);
            if (base->isError()) return base;
            if (base->kind != TypeKind::Struct) {
                Type* assoc = types.associated(base, static_cast<AssociatedTypeDecl*>(type->decl));
                if (base->kind == TypeKind::GenericParam || base->kind == TypeKind::Associated)
                    if (Type* equal = equalityFor(assoc)) return equal;  // `where T.Value == int`
                return assoc;
            }
            // A concrete type: its member type of that name (a typedef, typealias or nested struct).
            Found f = lookupMember(base, type->decl->name.text());
            for (Decl* d : f.decls)
                if (d->is<TypeAliasDecl>() || d->is<StructDecl>() || d->is<EnumDecl>())
                    return typeOfTypeDecl(d, f.subst);
            return types.errorType();  // the missing witness is diagnosed by the conformance check
        }
        case TypeKind::Array: return types.array(normalize(type->element), type->count);
        case TypeKind::Resource:
            return type->element ? types.resource(type->resource, normalize(type->element), texelNormOf(type)) : type;
        default: return type;
    }
}

}  // namespace facet::compiler::sema
