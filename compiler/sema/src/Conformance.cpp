// Conformance: a struct (or an extension of one) that claims an interface must have a member for each of its
// requirements, and for the requirements of every interface that one inherits, including those added later
// by `extension IFoo : IBar {}`. A missing requirement is reported at the conformance, naming the type, the
// interface and the requirement, with a note at the requirement.
#include "CheckerImpl.h"

namespace facet::compiler::sema {

bool Checker::findWitness(Type* concrete, Decl* req, const Substitution& subst, Decl*& nearMiss) {
    nearMiss = nullptr;
    Found f = lookupMember(concrete, req->name.text());
    if (auto* fn = req->as<FuncDecl>()) {
        resolveHeader(fn);
        const DeclInfo& ri = info(fn);
        Type* wantResult = substitute(ri.type, subst);
        std::vector<Type*> wantParams;
        for (Type* p : ri.paramTypes) wantParams.push_back(substitute(p, subst));
        for (Decl* d : f.decls) {
            auto* cand = d->as<FuncDecl>();
            if (!cand || cand == fn) continue;
            resolveHeader(cand);
            const DeclInfo& ci = info(cand);
            nearMiss = cand;
            if (ci.paramTypes.size() != wantParams.size()) continue;
            // A generic requirement (`illuminate<B : IBxDF>`) is met by a method generic in the same way: the
            // candidate's parameters are renamed to the requirement's and their bounds must be the same.
            uint32_t reqGenerics = fn->generics ? fn->generics->params.size() : 0;
            uint32_t candGenerics = cand->generics ? cand->generics->params.size() : 0;
            if (reqGenerics != candGenerics) continue;
            Substitution cs = f.subst;
            bool boundsMatch = true;
            for (uint32_t g = 0; g < candGenerics; ++g) {
                Decl* rp = fn->generics->params[g];
                Decl* cp = cand->generics->params[g];
                GenericArg a;
                if (auto* rt = rp->as<GenericTypeParamDecl>()) {
                    if (!cp->is<GenericTypeParamDecl>()) boundsMatch = false;
                    a.type = types.genericParam(rt);
                    resolveHeader(rp);
                    resolveHeader(cp);
                    if (info(rp).bases != info(cp).bases) boundsMatch = false;
                } else {
                    if (!cp->is<GenericValueParamDecl>()) boundsMatch = false;
                    a.value = IntVal::ofParam(rp->as<GenericValueParamDecl>());
                }
                cs.map.push_back({cp, a});
            }
            if (!boundsMatch) continue;
            bool same = substitute(ci.type, cs) == wantResult || wantResult->isError();
            for (size_t i = 0; same && i < wantParams.size(); ++i) {
                Type* have = substitute(ci.paramTypes[i], cs);
                same = have == wantParams[i] || wantParams[i]->isError() || have->isError();
            }
            if (same) return true;
        }
        // A requirement with a body is its own default: the conforming type need not provide it.
        if (fn->body) {
            nearMiss = fn;
            return true;
        }
        return false;
    }
    if (auto* ctor = req->as<ConstructorDecl>()) {
        // `__init(int a, int b)` in an interface: a constructor of the type with the same parameter types.
        resolveHeader(ctor);
        std::vector<Type*> want;
        for (Type* p : info(ctor).paramTypes) want.push_back(substitute(p, subst));
        if (concrete->kind != TypeKind::Struct) return false;
        std::vector<Decl*> ctors;
        auto addCtors = [&](ContainerDecl* c) {
            for (Decl* m : c->members)
                if (m->is<ConstructorDecl>()) ctors.push_back(m);
        };
        addCtors(static_cast<StructDecl*>(concrete->decl));
        for (const AppliedExtension& a : extensionsFor(concrete)) addCtors(a.ext);
        Substitution cs = lookupMember(concrete, "").subst;
        for (Decl* d : ctors) {
            resolveHeader(d);
            nearMiss = d;
            const std::vector<Type*>& have = info(d).paramTypes;
            if (have.size() != want.size()) continue;
            bool same = true;
            for (size_t i = 0; same && i < want.size(); ++i) {
                Type* h = substitute(have[i], cs);
                same = h == want[i] || h->isError() || want[i]->isError();
            }
            if (same) return true;
        }
        return false;
    }
    if (auto* var = req->as<VarDecl>(); var && var->modifiers.has(ModifierKind::Static)) {
        // `static const int value;`: a static member of the same name.
        for (Decl* d : f.decls)
            if (d != req && d->is<VarDecl>() && d->modifiers.has(ModifierKind::Static)) {
                nearMiss = d;
                return true;
            }
        return false;
    }
    if (auto* assoc = req->as<AssociatedTypeDecl>()) {
        resolveHeader(assoc);
        for (Decl* d : f.decls) {
            if (!d->is<TypeAliasDecl>() && !d->is<StructDecl>() && !d->is<EnumDecl>()) continue;
            Type* witness = typeOfTypeDecl(d, f.subst);
            for (Type* bound : info(assoc).bases) {
                if (bound->kind != TypeKind::Interface || conformsTo(witness, static_cast<InterfaceDecl*>(bound->decl))) continue;
                error(DiagCode::BoundNotSatisfied, nameSpan(d),
                      "type '" + typeName(witness) + "' does not conform to '" + typeName(bound) +
                          "', required by associated type '" + std::string(assoc->name.text()) + "'")
                    .note(nameSpan(assoc), "associated type declared here");
            }
            return true;
        }
        return false;
    }
    if (auto* prop = req->as<PropertyDecl>()) {
        // A property requirement is met by a property or a field of the same type.
        resolveHeader(prop);
        Type* want = substitute(info(prop).type, subst);
        for (Decl* d : f.decls) {
            if (!d->is<PropertyDecl>() && !d->is<VarDecl>()) continue;
            resolveHeader(d);
            nearMiss = d;
            Type* have = substitute(info(d).type, f.subst);
            if (have == want || have->isError() || want->isError()) return true;
        }
        return false;
    }
    if (auto* sub = req->as<SubscriptDecl>()) {
        // A subscript requirement is met by a subscript with the same index and element types.
        resolveHeader(sub);
        Type* want = substitute(info(sub).type, subst);
        for (Decl* d : f.decls) {
            auto* cand = d->as<SubscriptDecl>();
            if (!cand || cand == sub) continue;
            resolveHeader(cand);
            nearMiss = cand;
            const DeclInfo& ci = info(cand);
            if (ci.paramTypes.size() != info(sub).paramTypes.size()) continue;
            bool same = substitute(ci.type, f.subst) == want || want->isError();
            for (size_t i = 0; same && i < ci.paramTypes.size(); ++i)
                same = substitute(ci.paramTypes[i], f.subst) == substitute(info(sub).paramTypes[i], subst);
            if (same) return true;
        }
        return false;
    }
    return true;  // other members of an interface (fields, nested declarations) are not requirements
}

void Checker::checkConformances(AggregateDecl* agg) {
    resolveHeader(agg);
    Type* concrete = info(agg).type;
    if (concrete == nullptr || concrete->kind != TypeKind::Struct) return;
    for (uint32_t i = 0; i < agg->bases.size(); ++i) {
        Type* declared = agg->bases[i]->type;
        if (declared == nullptr || declared->kind != TypeKind::Interface) continue;
        checkCoreConformance(agg, i, static_cast<InterfaceDecl*>(declared->decl));
        std::vector<InterfaceDecl*> closure;
        interfaceClosure(static_cast<InterfaceDecl*>(declared->decl), closure);
        Substitution subst;
        subst.thisType = concrete;
        addInterfaceArgs(declared, subst);  // `G : IGen<float>`: IGen's requirements with T = float
        for (InterfaceDecl* iface : closure) {
            for (Decl* req : iface->members) {
                Decl* nearMiss = nullptr;
                if (findWitness(concrete, req, subst, nearMiss)) continue;
                std::string key = typeName(concrete) + "|" + std::to_string(reinterpret_cast<uintptr_t>(req));
                if (!m_reportedMissing.insert(key).second) continue;
                std::string what = req->is<AssociatedTypeDecl>() ? "associated type"
                                   : req->is<PropertyDecl>()     ? "property"
                                   : req->is<ConstructorDecl>()  ? "initializer"
                                   : req->is<VarDecl>()          ? "constant"
                                                                 : "method";
                Diagnostic& d = error(DiagCode::MissingRequirement, *agg->bases[i],
                                      "type '" + typeName(concrete) + "' does not conform to interface '" +
                                          std::string(iface->name.text()) + "': missing " + what + " '" +
                                          std::string(req->name.text()) + "'");
                d.note(nameSpan(req), "requirement '" + std::string(req->name.text()) + "' declared here");
                if (nearMiss) d.note(nameSpan(nearMiss), "'" + std::string(nearMiss->name.text()) + "' here has a different signature");
            }
        }
    }
}

}  // namespace facet::compiler::sema
