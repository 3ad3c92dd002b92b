// Witness tables: for each conformance a struct declares, and for each one an extension adds (to a struct, a
// builtin type, or to every type satisfying a blanket extension's bounds), one table per interface of the
// conformance's closure and per interface arguments (`IConvert<int>` and `IConvert<float>` are two). Each
// entry says which function (or associated type, or constant) satisfies a requirement and which leading
// generic arguments it takes; specialization picks the table whose pattern matches a concrete type.
#include "LowererImpl.h"

namespace facet::compiler::lower {

bool Lowerer::ownerArgs(const Decl* owner, Type* ownerType, std::vector<GenericArg>& out, const std::vector<GenericArg>* ifaceArgs) {
    out.clear();
    if (owner == nullptr) return true;
    auto* ext = owner->as<ExtensionDecl>();
    const bool ofInterface = ext && ext->checked && ext->checked->type &&
                             (ext->checked->type->kind == TypeKind::This || ext->checked->type->kind == TypeKind::Interface);
    if (owner->is<InterfaceDecl>() || ofInterface) {
        GenericArg self;
        self.type = ownerType;
        out.push_back(self);
        if (auto* iface = owner->as<InterfaceDecl>(); iface && iface->generics && !iface->generics->params.empty()) {
            // A generic interface's default body also takes the interface's arguments of this conformance.
            if (!ifaceArgs || ifaceArgs->size() != iface->generics->params.size()) return false;
            out.insert(out.end(), ifaceArgs->begin(), ifaceArgs->end());
        }
        return ownerType != nullptr;
    }
    if (ext && ext->generics && !ext->generics->params.empty())
        return ownerType && m_checker.matchExtension(ext, ownerType, out);
    if (ownerType && ownerType->kind == TypeKind::Struct) out = ownerType->args;
    return true;
}

void Lowerer::addTables(const Decl* conformer, Type* pattern, const std::vector<Type*>& bases) {
    for (Type* base : bases) {
        if (!base || base->kind != TypeKind::Interface) continue;
        for (InterfaceDecl* iface : m_checker.interfaceClosure(static_cast<InterfaceDecl*>(base->decl))) {
            std::vector<GenericArg> ifaceArgs = m_checker.interfaceArgs(base, iface);
            if (m_module->findWitnessTable(conformer, iface, ifaceArgs)) continue;
            ir::WitnessTable* table = m_module->newWitnessTable();
            table->conformer = conformer;
            table->iface = iface;
            table->pattern = pattern;
            table->ifaceArgs = ifaceArgs;
            Type* ifaceType = m_types.declType(TypeKind::Interface, iface, ifaceArgs);
            for (Decl* req : iface->members) {
                const bool isConstant = req->is<VarDecl>() && req->modifiers.has(ModifierKind::Static);
                const bool accessors = req->is<PropertyDecl>() || req->is<SubscriptDecl>();
                if (!req->is<FuncDecl>() && !req->is<ConstructorDecl>() && !req->is<AssociatedTypeDecl>() && !isConstant &&
                    !accessors)
                    continue;
                Decl* witness = m_checker.witnessFor(pattern, ifaceType, req);
                if (!witness) continue;  // already diagnosed by the checker
                if (accessors) {
                    // Property and subscript requirements: one entry per accessor (LowerMembers.cpp). Only
                    // structs provide them; a conformance an extension adds has no accessor witnesses, and
                    // specialization reports the missing entry.
                    auto* s = conformer->as<StructDecl>();
                    if (!s) continue;
                    addAccessorWitnesses(*table, *const_cast<StructDecl*>(s), pattern, *req, *witness);
                    for (auto& [key, w] : table->entries)
                        if (w.function && w.args.empty() && (key == req || key->parent == req))
                            ownerArgs(w.function->owner, pattern, w.args, &ifaceArgs);
                    continue;
                }
                ir::Witness w;
                if (req->is<AssociatedTypeDecl>()) {
                    w.type = typeOf(witness);
                    if (w.type && w.type->kind == TypeKind::TypeOf) w.type = w.type->element;
                } else if (isConstant) {
                    auto it = m_module->globalOf.find(witness);
                    if (it == m_module->globalOf.end()) continue;
                    w.value = it->second;
                } else {
                    auto it = m_module->functionOf.find(witness);
                    if (it == m_module->functionOf.end()) continue;
                    w.function = it->second;
                    // A method a base struct declares (or its extension): called on the conformer's base part.
                    const Decl* owner = w.function->owner;
                    if (auto* ext = owner ? owner->as<ExtensionDecl>() : nullptr) {
                        Type* t = ext->targetType ? ext->targetType->type : nullptr;
                        if (t && t->kind == TypeKind::TypeOf) t = t->element;
                        owner = structOf(t);
                    }
                    if (auto* s = conformer->as<StructDecl>(); s && owner && owner->is<StructDecl>() && owner != s && !w.function->isStatic) {
                        w.function = inheritedWitness(w.function, *const_cast<StructDecl*>(s), pattern);
                        if (!w.function) continue;
                    }
                    if (!ownerArgs(w.function->owner, pattern, w.args, &ifaceArgs)) continue;
                }
                table->entries[req] = w;
            }
            m_module->witnessTables.push_back(table);
        }
    }
}

void Lowerer::buildWitnessTables() {
    for (StructDecl* s : m_structDecls) {
        if (!s->checked) continue;
        // The conformer seen from inside its own generic parameters (`LightArray<L, N>`).
        Type* conformer = nullptr;
        if (ir::StructDef* def = m_module->structOf[s]) {
            std::vector<GenericArg> args;
            for (const ir::GenericParam& g : def->generics) {
                GenericArg a;
                if (g.isValue) a.value = IntVal::ofParam(static_cast<const GenericValueParamDecl*>(g.decl));
                else a.type = m_types.genericParam(const_cast<GenericTypeParamDecl*>(static_cast<const GenericTypeParamDecl*>(g.decl)));
                args.push_back(a);
            }
            conformer = m_types.declType(TypeKind::Struct, s, std::move(args));
        }
        // Its own conformances and those it inherits from its base struct (at any depth), with what extensions
        // of the bases add; its own extensions' conformances are tables of their own.
        std::vector<Type*> bases = s->checked->bases;
        const StructDecl* level = s;
        for (int depth = 0; level && level->checked && depth < 32; ++depth) {
            const StructDecl* next = nullptr;
            for (Type* b : level->checked->bases)
                if (b->kind == TypeKind::Struct && b->decl != level) next = static_cast<const StructDecl*>(b->decl);
            if (next && next->checked) {
                bases.insert(bases.end(), next->checked->bases.begin(), next->checked->bases.end());
                for (ExtensionDecl* ext : m_extensions[next])
                    if (ext->checked) bases.insert(bases.end(), ext->checked->bases.begin(), ext->checked->bases.end());
            }
            level = next;
        }
        addTables(s, conformer, bases);
    }
    for (ExtensionDecl* ext : m_extensionDecls)
        if (ext->checked && ext->checked->type && !ext->checked->type->isError()) addTables(ext, ext->checked->type, ext->checked->bases);
}

}  // namespace facet::compiler::lower
