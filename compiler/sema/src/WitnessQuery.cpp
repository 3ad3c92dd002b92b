// The checker's answers for the passes after it: which member satisfies a requirement, what an associated
// type stands for, substitution with normalization. They reuse the checker's own conformance and lookup code,
// so lowering and specialization agree with what was checked.
#include "CheckerImpl.h"
#include "facet/compiler/sema/SemanticChecker.h"

namespace facet::compiler {

ast::Decl* SemanticChecker::witnessFor(ast::Type* conformer, ast::Type* iface, ast::Decl* requirement) {
    sema::Checker& c = *m_impl;
    ast::Substitution subst;
    subst.thisType = conformer;
    if (iface) c.addInterfaceArgs(iface, subst);
    ast::Decl* found = nullptr;
    // findWitness leaves its last candidate in `found`; on success that candidate is the witness.
    if (!c.findWitness(conformer, requirement, subst, found)) return nullptr;
    if (found == nullptr) {
        // Associated types and fields are matched by name: take the member itself.
        sema::Found members = c.lookupMember(conformer, requirement->name.text());
        for (ast::Decl* d : members.decls)
            if (d != requirement) return d;
    }
    return found;
}

ast::Type* SemanticChecker::normalize(ast::Type* type) { return m_impl->normalize(type); }

ast::Type* SemanticChecker::substitute(ast::Type* type, const ast::Substitution& subst) {
    return m_impl->normalize(m_impl->substitute(type, subst));
}

bool SemanticChecker::isBuiltinConformance(ast::Type* type, const ast::InterfaceDecl* iface) {
    sema::CoreInterface c;
    return m_impl->coreOf(iface, c) && (sema::builtinTypeConformances(type) & sema::coreBit(c)) != 0;
}

std::vector<ast::InterfaceDecl*> SemanticChecker::interfaceClosure(ast::InterfaceDecl* iface) {
    std::vector<ast::InterfaceDecl*> out;
    m_impl->interfaceClosure(iface, out);
    return out;
}

}  // namespace facet::compiler
