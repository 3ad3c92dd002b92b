// Which extensions apply to a type. An extension names its target with a type pattern: a struct or interface
// (`extension Apple`), a builtin type (`extension int`, `extension<let N : int> vector<float, N>`), an
// application of a generic struct over the extension's own parameters (`extension<T : IFoo> Holder<T>`),
// or one of those parameters alone: a blanket extension (`extension<T : IFoo> T : IBar`) of every type that
// satisfies its bounds. An extension with generic parameters applies to a type when the pattern matches it
// and the matched arguments satisfy the extension's bounds and where clauses, as Slang decides it.
#include <algorithm>

#include "CheckerImpl.h"

namespace facet::compiler::sema {

namespace {

bool isBuiltinTarget(const Type* t) {
    return t->kind == TypeKind::Scalar || t->kind == TypeKind::Vector || t->kind == TypeKind::Matrix;
}

}  // namespace

bool Checker::isBlanketExtension(const ExtensionDecl* ext) {
    Type* target = info(const_cast<ExtensionDecl*>(ext)).type;
    return target && target->kind == TypeKind::GenericParam && ext->generics &&
           std::find(ext->generics->params.begin(), ext->generics->params.end(), target->decl) != ext->generics->params.end();
}

bool Checker::extensionApplies(ExtensionDecl* ext, Type* subject, std::vector<GenericArg>* matched) {
    if (matched) matched->clear();
    Type* target = info(ext).type;
    if (target == nullptr || target->isError() || subject == nullptr || subject->isError()) return false;
    GenericParamList* generics = ext->generics;
    if (generics == nullptr || generics->params.empty()) {
        // No parameters: the target is the one type it extends; `extension S` of a generic S (its own
        // parameters) extends every application, `extension Box<int>` only that one.
        if (target->kind == TypeKind::Struct && subject->kind == TypeKind::Struct && subject->decl == target->decl &&
            target == selfTypeOf(static_cast<AggregateDecl*>(target->decl)))
            return true;
        return target == subject;
    }
    // A blanket extension asked about a type while deciding that very question (its bound is satisfied through
    // the extension itself) does not apply: the recursion stops here instead of looping.
    std::pair<const ExtensionDecl*, const Type*> key{ext, subject};
    if (std::find(m_applying.begin(), m_applying.end(), key) != m_applying.end()) return false;
    if (m_applying.size() >= kMaxBaseDepth) return false;
    m_applying.push_back(key);
    struct Pop {
        std::vector<std::pair<const ExtensionDecl*, const Type*>>& v;
        ~Pop() { v.pop_back(); }
    } pop{m_applying};
    Substitution s;
    unify(target, subject, generics, s);
    for (Decl* p : generics->params)
        if (!s.find(p)) return false;
    if (substitute(target, s) != subject) return false;
    if (!boundsHold(generics, s)) return false;
    if (matched)
        for (Decl* p : generics->params) matched->push_back(*s.find(p));
    return true;
}

bool Checker::boundsHold(GenericParamList* generics, const Substitution& subst) {
    for (Decl* p : generics->params) {
        auto* tp = p->as<GenericTypeParamDecl>();
        if (!tp) continue;
        resolveHeader(tp);
        const GenericArg* arg = subst.find(tp);
        if (!arg || !arg->type) return false;
        for (Type* bound : info(tp).bases)
            if (bound->kind == TypeKind::Interface && !conformsTo(arg->type, static_cast<InterfaceDecl*>(bound->decl)))
                return false;
    }
    for (GenericConstraintDecl* c : generics->constraints) {
        resolveHeader(c);
        Type* subject = substitute(info(c).type, subst);
        if (subject->isError()) continue;
        for (Type* bound : info(c).bases)
            if (bound->kind == TypeKind::Interface && !conformsTo(subject, static_cast<InterfaceDecl*>(bound->decl)))
                return false;
        if (Type* equal = info(c).equalType) {
            Type* want = substitute(equal, subst);
            if (!want->isError() && want != subject) return false;
        }
    }
    return true;
}

std::vector<Checker::AppliedExtension> Checker::extensionsFor(Type* type) {
    std::vector<AppliedExtension> out;
    if (type == nullptr || type->isError()) return out;
    // Asked at every member lookup and conformance query: most programs extend nothing.
    if (m_extensions.empty() && m_builtinExtensions.empty() && m_blanketExtensions.empty()) return out;
    auto consider = [&](ExtensionDecl* ext) {
        AppliedExtension a;
        a.ext = ext;
        if (extensionApplies(ext, type, &a.args)) out.push_back(std::move(a));
    };
    if (type->kind == TypeKind::Struct) {
        auto it = m_extensions.find(type->decl);
        if (it != m_extensions.end())
            for (ExtensionDecl* ext : it->second) consider(ext);
    }
    if (isBuiltinTarget(type))
        for (ExtensionDecl* ext : m_builtinExtensions) consider(ext);
    // Blanket extensions apply to structs, builtin types and to generic parameters and associated types
    // through their bounds (never to interfaces themselves: those are extended by `extension IFoo`).
    if (type->kind == TypeKind::Struct || isBuiltinTarget(type) || type->kind == TypeKind::GenericParam ||
        type->kind == TypeKind::Associated || type->kind == TypeKind::This)
        for (ExtensionDecl* ext : m_blanketExtensions) consider(ext);
    return out;
}

bool Checker::checkConformanceUnique(Type* type, InterfaceDecl* iface, const Node& at) {
    // The struct's own conformances come first; otherwise, among the extensions that give the interface, one
    // must be more specific than the others (non-generic, then generic of the struct, then blanket).
    if (type == nullptr || (type->kind != TypeKind::Struct && type->kind != TypeKind::Scalar && type->kind != TypeKind::Vector &&
                            type->kind != TypeKind::Matrix))
        return true;
    std::vector<InterfaceDecl*> closure;
    if (type->kind == TypeKind::Struct) {
        resolveHeader(type->decl);
        for (Type* b : info(type->decl).bases)
            if (b->kind == TypeKind::Interface) interfaceClosure(static_cast<InterfaceDecl*>(b->decl), closure);
        if (std::find(closure.begin(), closure.end(), iface) != closure.end()) return true;
    }
    int bestRank = 4;
    std::vector<ExtensionDecl*> best;
    for (const AppliedExtension& a : extensionsFor(type)) {
        closure.clear();
        resolveHeader(a.ext);
        for (Type* b : info(a.ext).bases)
            if (b->kind == TypeKind::Interface) interfaceClosure(static_cast<InterfaceDecl*>(b->decl), closure);
        if (std::find(closure.begin(), closure.end(), iface) == closure.end()) continue;
        int rank = !a.ext->generics || a.ext->generics->params.empty() ? 1 : isBlanketExtension(a.ext) ? 3 : 2;
        if (rank < bestRank) {
            bestRank = rank;
            best.clear();
        }
        if (rank == bestRank) best.push_back(a.ext);
    }
    if (best.size() < 2) return true;
    error(DiagCode::AmbiguousConformance, at,
          "type '" + typeName(type) + "' conforms to '" + std::string(iface->name.text()) +
              "' through two extensions, neither more specific than the other")
        .note(best[0]->span, "one conformance is here")
        .note(best[1]->span, "another is here");
    return false;
}

void Checker::addExtensionArgs(const AppliedExtension& applied, Substitution& subst) {
    if (!applied.ext->generics) return;
    for (size_t i = 0; i < applied.args.size() && i < applied.ext->generics->params.size(); ++i)
        if (!subst.find(applied.ext->generics->params[i])) subst.map.push_back({applied.ext->generics->params[i], applied.args[i]});
}

}  // namespace facet::compiler::sema

namespace facet::compiler {

bool SemanticChecker::matchExtension(const ast::ExtensionDecl* ext, ast::Type* subject, std::vector<ast::GenericArg>& args) {
    return m_impl->extensionApplies(const_cast<ast::ExtensionDecl*>(ext), m_impl->normalize(subject), &args);
}

}  // namespace facet::compiler
