// SemanticChecker::fieldsOf: the data members of a concrete struct type as the layout stage sees them, with
// the struct's generic arguments substituted and associated types of concrete types replaced by their
// definitions (`LightArray<PointLight, 4>.lights` is `PointLight[4]`, `Stack<M>.pattern` of type `M.Pattern`
// is `Lambertian` when M = TexturedLambertian). Asked after checkModule; resolves lazily what it needs.
#include "CheckerImpl.h"

namespace facet::compiler {

namespace {

using namespace ast;

constexpr uint32_t kMaxDepth = 32;  // base-struct chains and nested generic arguments (a cycle stops here)

// Checker::normalize resolves associated types at the top of a type, in array elements and in resource
// elements, but not inside a struct's generic arguments: do that too, so `Wrapper<M.Pattern>` seen with a
// concrete M is the very type `Wrapper<Lambertian>` (types are compared by pointer) and its own fields
// substitute to concrete types.
Type* normalizeDeep(sema::Checker& c, Type* type, uint32_t depth) {
    if (type == nullptr || depth > kMaxDepth) return type;
    Type* t = c.normalize(type);
    switch (t->kind) {
        case TypeKind::Array: {
            Type* elem = normalizeDeep(c, t->element, depth + 1);
            return elem == t->element ? t : c.types.array(elem, t->count);
        }
        case TypeKind::Resource: {
            if (t->element == nullptr) return t;
            Type* elem = normalizeDeep(c, t->element, depth + 1);
            return elem == t->element ? t : c.types.resource(t->resource, elem, texelNormOf(t));
        }
        case TypeKind::Struct: {
            if (t->args.empty()) return t;
            std::vector<GenericArg> args = t->args;
            bool changed = false;
            for (GenericArg& a : args)
                if (a.type) {
                    Type* n = normalizeDeep(c, a.type, depth + 1);
                    changed |= n != a.type;
                    a.type = n;
                }
            return changed ? c.types.declType(TypeKind::Struct, t->decl, std::move(args)) : t;
        }
        default:
            return t;
    }
}

void collectFields(sema::Checker& c, Type* type, std::vector<FieldInfo>& out, uint32_t depth) {
    if (type == nullptr || type->kind != TypeKind::Struct || depth > kMaxDepth) return;
    auto* decl = static_cast<StructDecl*>(type->decl);
    c.resolveHeader(decl);
    Substitution subst = c.genericSubst(decl->generics, type->args);
    subst.thisType = type;
    // Struct inheritance: the base part is the first member, a value of the base type (as lowering builds
    // it, so `D` converts to `B` as a field access); interface bases hold no data.
    for (Type* base : c.info(decl).bases)
        if (base->kind == TypeKind::Struct && base->decl != decl) {
            FieldInfo field;
            field.name = "_base";
            field.type = normalizeDeep(c, c.substitute(base, subst), 0);
            out.push_back(field);
            break;
        }
    for (Decl* member : decl->members) {
        auto* var = member->as<VarDecl>();
        if (var == nullptr || var->modifiers.has(ModifierKind::Static)) continue;  // statics are no storage
        c.resolveHeader(var);
        FieldInfo field;
        field.name = var->name.text();
        field.decl = var;
        field.type = normalizeDeep(c, c.substitute(c.info(var).type, subst), 0);
        field.modifiers = var->modifiers;
        out.push_back(field);
    }
}

}  // namespace

std::vector<FieldInfo> sema::dataFieldsOf(sema::Checker& checker, ast::Type* concreteStruct) {
    std::vector<FieldInfo> fields;
    collectFields(checker, concreteStruct, fields, 0);
    return fields;
}

std::vector<FieldInfo> SemanticChecker::fieldsOf(ast::Type* concreteStruct) { return sema::dataFieldsOf(*m_impl, concreteStruct); }

}  // namespace facet::compiler
