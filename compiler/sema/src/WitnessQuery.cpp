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

namespace {

std::vector<ast::GenericArg> argsFrom(const ast::Substitution& subst, const ast::InterfaceDecl* iface) {
    std::vector<ast::GenericArg> out;
    if (!iface->generics) return out;
    for (ast::Decl* p : iface->generics->params) {
        const ast::GenericArg* a = subst.find(p);
        if (!a) return {};
        out.push_back(*a);
    }
    return out;
}

}  // namespace

std::vector<ast::GenericArg> SemanticChecker::interfaceArgs(ast::Type* appliedBase, const ast::InterfaceDecl* iface) {
    ast::Substitution subst;
    m_impl->addInterfaceArgs(appliedBase, subst);
    return argsFrom(subst, iface);
}

std::vector<ast::GenericArg> SemanticChecker::interfaceArgsOf(ast::Type* subject, const ast::InterfaceDecl* iface) {
    if (!iface->generics || !subject) return {};
    ast::Substitution subst;
    sema::Checker& c = *m_impl;
    if (subject->kind == ast::TypeKind::This && subject->decl == iface) {
        // Inside the interface (a default body): its own parameters.
        std::vector<ast::GenericArg> own;
        for (ast::Decl* p : iface->generics->params) {
            ast::GenericArg a;
            if (auto* tp = p->as<ast::GenericTypeParamDecl>()) a.type = c.types.genericParam(tp);
            else a.value = ast::IntVal::ofParam(p->as<ast::GenericValueParamDecl>());
            own.push_back(a);
        }
        return own;
    }
    if (subject->kind == ast::TypeKind::Struct) {
        c.resolveHeader(subject->decl);
        for (ast::Type* b : c.info(subject->decl).bases) c.addInterfaceArgs(b, subst);
    } else {
        c.addBoundArgs(subject, subst);
    }
    return argsFrom(subst, iface);
}

ast::ConstructorDecl* SemanticChecker::defaultConstructorRequirement(ast::Type* type) {
    if (!type || (type->kind != ast::TypeKind::GenericParam && type->kind != ast::TypeKind::Associated &&
                  type->kind != ast::TypeKind::This))
        return nullptr;
    std::vector<ast::InterfaceDecl*> ifaces;
    m_impl->conformances(type, ifaces);
    for (ast::InterfaceDecl* i : ifaces)
        for (ast::Decl* m : i->members)
            if (auto* ctor = m->as<ast::ConstructorDecl>(); ctor && ctor->params.empty()) return ctor;
    return nullptr;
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
