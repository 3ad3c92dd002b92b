// Initialization of structs, with Slang's rules (user guide "Initializers", language reference "Structures",
// proposal SP#004): a struct with `__init`s is built by one of them, whether written `S(args)` or `S s =
// {args}` (`{}` calls the one taking no arguments); a struct without any has a memberwise initializer whose
// parameters are its base's (when the base has no constructors either) and then its fields, each with the
// field's default value; an initializer list that does not match it member by member is read flat, C style.
// Lowering (LowerInit.cpp) builds the values; here the forms are chosen and checked.
#include "CheckerImpl.h"

namespace facet::compiler::sema {

namespace {

std::string quoted(std::string_view s) { return "'" + std::string(s) + "'"; }

bool isAggregateLike(const Type* t) {
    return t->kind == TypeKind::Struct || t->kind == TypeKind::Array || t->kind == TypeKind::Vector ||
           t->kind == TypeKind::Matrix;
}

}  // namespace

std::vector<Decl*> Checker::constructorsOf(StructDecl* decl) {
    std::vector<Decl*> out;
    for (Decl* m : decl->members)
        if (m->is<ConstructorDecl>()) out.push_back(m);
    for (ExtensionDecl* ext : extensionsOf(decl))
        for (Decl* m : ext->members)
            if (m->is<ConstructorDecl>()) out.push_back(m);
    return out;
}

Type* Checker::baseStructOf(Type* type) {
    if (type == nullptr || type->kind != TypeKind::Struct) return nullptr;
    auto* decl = static_cast<StructDecl*>(type->decl);
    resolveHeader(decl);
    for (Type* base : info(decl).bases)
        if (base->kind == TypeKind::Struct && base->decl != decl) {
            if (decl->generics == nullptr || type->args.empty()) return base;
            return substitute(base, genericSubst(decl->generics, type->args));
        }
    return nullptr;
}

bool Checker::memberwiseSlots(Type* type, std::vector<Type*>& slots, Type*& blocking, uint32_t depth) {
    if (depth > kMaxBaseDepth) return true;  // a cycle of bases, diagnosed where it is declared
    auto* decl = static_cast<StructDecl*>(type->decl);
    if (Type* base = baseStructOf(type)) {
        if (!constructorsOf(static_cast<StructDecl*>(base->decl)).empty()) {
            blocking = base;
            return false;
        }
        if (!memberwiseSlots(base, slots, blocking, depth + 1)) return false;
    }
    Substitution s = lookupMember(type, "").subst;
    for (Decl* m : decl->members)
        if (auto* v = m->as<VarDecl>(); v && !v->modifiers.has(ModifierKind::Static)) {
            resolveHeader(v);
            slots.push_back(substitute(info(v).type, s));
        }
    return true;
}

Type* Checker::constructStruct(CallExpr* expr, Type* type, const std::vector<Type*>& args) {
    auto* decl = static_cast<StructDecl*>(type->decl);
    auto bad = [&](const std::string& why) {
        std::string list = "(";
        for (size_t i = 0; i < args.size(); ++i) list += (i ? ", " : "") + typeName(args[i]);
        error(DiagCode::InvalidConstructor, *expr, "cannot construct " + quoted(typeName(type)) + " from " + list + "): " + why);
        return types.errorType();
    };
    for (Type* a : args)
        if (a->kind == TypeKind::Struct) resolveHeader(a->decl);
    // One argument of the type itself, or of a struct derived from it, is a cast (a copy), as in Slang.
    if (args.size() == 1 && args[0]->kind == TypeKind::Struct && convertible(args[0], type)) return type;
    std::vector<Decl*> ctors = constructorsOf(decl);
    if (!ctors.empty()) {
        Callee callee;
        callee.kind = Callee::Kind::Functions;
        callee.functions = std::move(ctors);
        callee.subst = lookupMember(type, "").subst;
        Type* t = callFunctions(expr, callee, args);
        return t->isError() ? t : type;
    }
    std::vector<Type*> slots;
    Type* blocking = nullptr;
    if (!memberwiseSlots(type, slots, blocking)) {
        if (args.empty()) return type;  // default initialization: the base's own `__init()` runs
        error(DiagCode::NoMemberwiseInit, *expr,
              "cannot construct " + quoted(typeName(type)) + " member by member: its base " + quoted(typeName(blocking)) +
                  " declares constructors, so " + quoted(typeName(type)) + " needs its own `__init`")
            .note(nameSpan(blocking->decl), "base declared here");
        return types.errorType();
    }
    if (args.size() > slots.size())
        return bad("it has " + std::to_string(slots.size()) + " members and no constructor");
    for (size_t i = 0; i < args.size(); ++i) requireConvertible(expr->args[i], args[i], slots[i], "member initializer");
    return type;
}

CallExpr* Checker::constructorCallFor(InitListExpr* list, Type* type) {
    auto* callee = m_context.make<NameExpr>();
    callee->span = list->span;
    callee->name = type->decl->name;
    callee->type = types.typeOf(type);
    auto* call = m_context.make<CallExpr>();
    call->span = list->span;
    call->callee = callee;
    call->args = list->elements;
    std::vector<Type*> args;
    for (Expr* e : list->elements) {
        if (e->is<InitListExpr>()) {
            error(DiagCode::InvalidConstructor, *e,
                  "a nested initializer list cannot be an argument of " + quoted(typeName(type)) +
                      "'s constructor: construct the argument explicitly");
            typeSubtree(list);
            list->type = types.errorType();
            return nullptr;
        }
        args.push_back(checkValue(e));
    }
    call->type = constructStruct(call, type, args);
    if (call->type->isError()) return nullptr;
    return call;
}

Type* Checker::checkInitList(InitListExpr* list, Type* target) {
    if (target && target->kind == TypeKind::Struct) {
        list->type = target;
        auto* decl = static_cast<StructDecl*>(target->decl);
        std::vector<Decl*> ctors = constructorsOf(decl);
        bool hasDefaultCtor = false;
        for (Decl* d : ctors) {
            uint32_t required = 0;
            for (ParamDecl* p : static_cast<ConstructorDecl*>(d)->params) required += p->init ? 0 : 1;
            hasDefaultCtor |= required == 0;
        }
        // With constructors the list is a call of one (`{}` of the one without arguments). `{}` for a struct
        // whose constructors all take arguments default-initializes it, as before Slang made that an error.
        if (!ctors.empty() && (!list->elements.empty() || hasDefaultCtor)) {
            list->construction = constructorCallFor(list, target);
            return list->type;
        }
        std::vector<Type*> slots;
        Type* blocking = nullptr;
        if (!memberwiseSlots(target, slots, blocking)) {
            if (list->elements.empty()) return target;
            error(DiagCode::NoMemberwiseInit, *list,
                  "cannot initialize " + quoted(typeName(target)) + " from an initializer list: its base " +
                      quoted(typeName(blocking)) + " declares constructors, so " + quoted(typeName(target)) +
                      " needs its own `__init`")
                .note(nameSpan(blocking->decl), "base declared here");
            typeSubtree(list);
            list->type = target;
            return target;
        }
        // Member by member when every element converts to its member (nested lists to aggregate members);
        // otherwise the elements are read flat into the struct's leaves (Slang's legacy C-style rule).
        bool members = list->elements.size() <= slots.size();
        std::vector<Type*> elementTypes(list->elements.size(), nullptr);
        for (uint32_t i = 0; i < list->elements.size(); ++i) {
            Expr* e = list->elements[i];
            if (e->is<InitListExpr>()) {
                if (members && !isAggregateLike(slots[i])) members = false;
                continue;
            }
            elementTypes[i] = checkValue(e);
            if (members && !convertible(elementTypes[i], slots[i])) members = false;
        }
        for (uint32_t i = 0; i < list->elements.size(); ++i)
            if (auto* nested = list->elements[i]->as<InitListExpr>())
                nested->type = checkInitList(nested, members ? slots[i] : nullptr);
        list->elementsAreMembers = members;
        return target;
    }
    std::vector<Type*> fieldTypes;
    if (target && target->kind == TypeKind::Array) {
        uint64_t n = target->count.isConst() ? uint64_t(target->count.value) : list->elements.size();
        if (list->elements.size() <= n) fieldTypes.assign(list->elements.size(), target->element);
    } else if (target && target->kind == TypeKind::Vector && list->elements.size() == target->cols) {
        fieldTypes.assign(target->cols, types.scalar(target->scalar));
    }
    // Elements match the target's fields one to one; otherwise HLSL flattens the list, which is only checked
    // for its elements being values.
    bool direct = !fieldTypes.empty() && fieldTypes.size() == list->elements.size();
    for (uint32_t i = 0; i < list->elements.size(); ++i) {
        if (direct) checkExprAs(list->elements[i], fieldTypes[i], "initializer");
        else if (auto* nested = list->elements[i]->as<InitListExpr>()) list->elements[i]->type = checkInitList(nested, nullptr);
        else checkValue(list->elements[i]);
    }
    Type* t = target ? target : types.errorType();
    list->type = t;
    return t;
}

}  // namespace facet::compiler::sema
