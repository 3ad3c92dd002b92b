// Where clauses on associated types: `where T.Item : IPrice` gives T.Item bounds inside the generic, and the
// type equality `where T.Value == int` makes T.Value stand for int there (and is checked at each use of the
// generic, by checkBounds). Constraints on a generic parameter itself join its bounds in resolveHeader.
#include "CheckerImpl.h"

namespace facet::compiler::sema {

void Checker::constraintsOn(Type* type, std::vector<GenericConstraintDecl*>& out) {
    Type* root = type;
    while (root && root->kind == TypeKind::Associated) root = root->base;
    if (root == nullptr || root == type || root->kind != TypeKind::GenericParam) return;
    auto it = m_paramLists.find(root->decl);
    if (it == m_paramLists.end() || it->second == nullptr) return;
    for (GenericConstraintDecl* c : it->second->constraints) {
        // A constraint being resolved right now (its subject is this very type) is not known yet.
        if (info(c).state == DeclInfo::State::Resolving) continue;
        resolveHeader(c);
        if (info(c).type == type) out.push_back(c);
    }
}

void Checker::addConstraintBounds(Type* type, std::vector<Type*>& bases) {
    if (type->kind != TypeKind::Associated) return;
    std::vector<GenericConstraintDecl*> constraints;
    constraintsOn(type, constraints);
    for (GenericConstraintDecl* c : constraints) bases.insert(bases.end(), info(c).bases.begin(), info(c).bases.end());
}

Type* Checker::equalityFor(Type* type) {
    std::vector<GenericConstraintDecl*> constraints;
    constraintsOn(type, constraints);
    for (GenericConstraintDecl* c : constraints)
        if (info(c).equalType && !info(c).equalType->isError()) return info(c).equalType;
    return nullptr;
}

}  // namespace facet::compiler::sema
