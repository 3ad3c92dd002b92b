#pragma once
// Helpers on the declarations and expressions of Slang's members beyond fields and methods (properties and
// subscripts with their accessors), shared by the checker and by lowering so that both read them one way.
#include <algorithm>
#include <vector>

#include "facet/compiler/ast/Decl.h"

namespace facet::compiler::ast {

/// The accessors of a property or subscript (empty for other declarations).
inline ArenaSpan<AccessorDecl*> accessorsOf(const Decl* owner) {
    if (auto* p = owner ? owner->as<PropertyDecl>() : nullptr) return p->accessors;
    if (auto* s = owner ? owner->as<SubscriptDecl>() : nullptr) return s->accessors;
    return {};
}

/// The accessor of `kind` of a property or subscript; null when it has none.
inline AccessorDecl* findAccessor(const Decl* owner, AccessorKind kind) {
    for (AccessorDecl* a : accessorsOf(owner))
        if (a->accessorKind == kind) return a;
    return nullptr;
}

/// A property or subscript declared without accessors (`property T name;`, `__subscript(int i) -> T;` in an
/// interface) has an implied getter.
inline bool isReadableMember(const Decl* owner) {
    return accessorsOf(owner).empty() || findAccessor(owner, AccessorKind::Get) || findAccessor(owner, AccessorKind::Ref);
}
inline bool isWritableMember(const Decl* owner) {
    return findAccessor(owner, AccessorKind::Set) || findAccessor(owner, AccessorKind::Ref);
}

/// The indices of `s[i, j]` (written as one comma expression, not in parentheses), of `s[i]`, or of `s[]`.
inline std::vector<Expr*> subscriptIndices(const IndexExpr* expr) {
    std::vector<Expr*> out;
    Expr* e = expr->index;
    if (!e) return out;
    // `a, b, c` parses as `(a, b), c`: the spine is walked from the right.
    while (auto* comma = e->as<BinaryExpr>()) {
        if (comma->op != BinaryOp::Comma) break;
        out.push_back(comma->rhs);
        e = comma->lhs;
    }
    out.push_back(e);
    std::reverse(out.begin(), out.end());
    return out;
}

}  // namespace facet::compiler::ast
