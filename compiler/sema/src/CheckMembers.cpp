// Members beyond fields and methods, as Slang has them: `__subscript`s (one, several or no indices, chosen
// by overload resolution like calls), properties read and written through their accessors, immutable `let`
// values, and operator overloads (free, static and instance `operator+` ..., unary operators, comparisons,
// compound assignment through an explicit `operator+=` or through `operator+`).
#include "CheckerImpl.h"
#include "facet/compiler/ast/Members.h"

namespace facet::compiler::sema {

namespace {

std::string quoted(std::string_view s) { return "'" + std::string(s) + "'"; }

Expr* stripParens(Expr* e) {
    while (auto* p = e->as<ParenExpr>()) e = p->inner;
    return e;
}

std::string typeList(const std::vector<Type*>& types) {
    std::string s = "(";
    for (size_t i = 0; i < types.size(); ++i) s += (i ? ", " : "") + typeName(types[i]);
    return s + ")";
}

bool isMemberOfType(const Decl* d) {
    const Decl* p = d->parent;
    return p && (p->is<StructDecl>() || p->is<ExtensionDecl>() || p->is<InterfaceDecl>());
}

}  // namespace

Type* Checker::checkSubscript(IndexExpr* expr, Type* base) {
    Found found = lookupMember(base, "__subscript");
    std::vector<SubscriptDecl*> all;
    for (Decl* d : found.decls)
        if (auto* s = d->as<SubscriptDecl>()) all.push_back(s);
    if (all.empty()) return nullptr;
    std::vector<Expr*> indices = subscriptIndices(expr);
    std::vector<Type*> args;
    for (Expr* i : indices) args.push_back(checkValue(i));
    // The commas that separate the indices are no operators: each gets its right index's type.
    for (Expr* e = expr->index; e && e->is<BinaryExpr>() && static_cast<BinaryExpr*>(e)->op == BinaryOp::Comma;
         e = static_cast<BinaryExpr*>(e)->lhs)
        e->type = static_cast<BinaryExpr*>(e)->rhs->type;
    for (Type* a : args)
        if (a->isError()) return a;
    SubscriptDecl* best = nullptr;
    SubscriptDecl* ambiguous = nullptr;
    int bestCost = kNoConversion;
    bool arityMatched = false;
    for (SubscriptDecl* s : all) {
        resolveHeader(s);
        const DeclInfo& si = info(s);
        size_t required = 0;
        for (ParamDecl* p : s->params)
            if (!p->init) ++required;
        if (args.size() < required || args.size() > s->params.size()) continue;
        arityMatched = true;
        int cost = 0;
        for (size_t i = 0; i < args.size() && cost < kNoConversion; ++i)
            cost += valueConversionCost(args[i], substitute(si.paramTypes[i], found.subst));
        if (cost >= kNoConversion) continue;
        if (cost < bestCost) {
            best = s, bestCost = cost, ambiguous = nullptr;
        } else if (cost == bestCost) {
            ambiguous = s;
        }
    }
    auto candidates = [&](Diagnostic& d) {
        for (size_t i = 0; i < all.size() && i < 4; ++i)
            d.note(nameSpan(all[i]), "candidate __subscript" + typeList(info(all[i]).paramTypes));
    };
    std::string owner = quoted(typeName(base));
    if (!arityMatched) {
        candidates(error(DiagCode::SubscriptIndexCount, *expr,
                         "no subscript of " + owner + " takes " + std::to_string(args.size()) +
                             (args.size() == 1 ? " index" : " indices")));
        return types.errorType();
    }
    if (!best) {
        candidates(error(DiagCode::NoMatchingOverload, *expr, "no subscript of " + owner + " takes the indices " + typeList(args)));
        return types.errorType();
    }
    if (ambiguous) {
        candidates(error(DiagCode::AmbiguousCall, *expr, "the subscript of " + owner + " with " + typeList(args) + " is ambiguous"));
        return types.errorType();
    }
    resolved[expr] = best;
    checkReadable(expr, best);
    return substitute(info(best).type, found.subst);
}

void Checker::checkReadable(Expr* expr, Decl* member) {
    if (expr == assignTarget || isReadableMember(member)) return;
    std::string what = member->is<PropertyDecl>() ? "property " + quoted(member->name.text()) : std::string("this subscript");
    error(DiagCode::NoGetter, *expr, "cannot read " + what + ": it has no 'get' accessor, it can only be assigned")
        .note(nameSpan(member), "declared here");
}

void Checker::reportNotAssignable(Expr* target, const std::string& message) {
    // The reason is found along the access path: `let s = ...; s.x = 1` names `s`.
    for (Expr* e = stripParens(target);; ) {
        Decl* d = e->resolvedDecl;
        if (d && (d->is<PropertyDecl>() || d->is<SubscriptDecl>()) && !isWritableMember(d)) {
            std::string what = d->is<PropertyDecl>() ? "property " + quoted(d->name.text()) : std::string("this subscript");
            error(DiagCode::NoSetter, *target, "cannot assign to " + what + ": it has no 'set' accessor")
                .note(nameSpan(d), "declared here");
            return;
        }
        if (auto* v = d ? d->as<VarDecl>() : nullptr; v && v->syntax == VarSyntax::Let) {
            error(DiagCode::ImmutableValue, *target,
                  "cannot assign to " + quoted(v->name.text()) + ": it is declared with 'let', which is immutable")
                .note(nameSpan(v), "declared here");
            return;
        }
        if (auto* m = e->as<MemberExpr>()) e = stripParens(m->base);
        else if (auto* ix = e->as<IndexExpr>()) e = stripParens(ix->base);
        else break;
    }
    error(DiagCode::NotAssignable, *target, message);
}

Type* Checker::checkOverloadedOperator(Expr* expr, std::string_view op, const std::vector<Expr*>& operands,
                                       const std::vector<Type*>& argTypes) {
    for (Type* t : argTypes)
        if (t->isError()) return t;
    // Instance operators of the first operand's type take the other operands as arguments.
    Callee member;
    member.kind = Callee::Kind::Functions;
    bool memberArity = false;
    // A type parameter's operators are the instance operators its bounds require (`This operator+(This)`).
    const Type* first = argTypes[0];
    const bool parameter = first->kind == TypeKind::GenericParam || first->kind == TypeKind::This || first->kind == TypeKind::Associated;
    if (first->kind == TypeKind::Struct || parameter) {
        Found f = lookupMember(argTypes[0], op);
        for (Decl* d : f.decls)
            if (auto* fn = d->as<FuncDecl>(); fn && fn->isOperator && !fn->modifiers.has(ModifierKind::Static)) {
                member.functions.push_back(fn);
                if (fn->params.size() + 1 == operands.size()) memberArity = true;
            }
        member.subst = f.subst;
    }
    // Free operators in every enclosing scope (an inner scope's operator does not hide an outer one: they
    // overload), and the static operators of the operands' struct types.
    Callee free;
    free.kind = Callee::Kind::Functions;
    auto addFree = [&](Decl* d) {
        auto* fn = d->as<FuncDecl>();
        if (fn && fn->isOperator && std::find(free.functions.begin(), free.functions.end(), d) == free.functions.end())
            free.functions.push_back(d);
    };
    for (Scope* s = scope; s; s = s->parent)
        if (auto named = s->names.find(op); named != s->names.end())
            for (Decl* d : named->second)
                if (!isMemberOfType(d)) addFree(d);
    for (Type* t : argTypes)
        if (t->kind == TypeKind::Struct) {
            Found f = lookupMember(t, op);
            for (Decl* d : f.decls)
                if (d->modifiers.has(ModifierKind::Static)) {
                    addFree(d);
                    free.subst = f.subst;
                }
        }
    if (parameter && !memberArity) return nullptr;  // the builtin rules (or their diagnostic) apply
    if (!memberArity && free.functions.empty()) return nullptr;
    SourceLoc loc = expr->span.begin;
    CallExpr* call = m_context.make<CallExpr>();
    call->span = expr->span;
    std::vector<Type*> callArgs;
    Callee* chosen;
    if (memberArity) {
        auto* callee = m_context.make<MemberExpr>();
        callee->span = expr->span;
        callee->base = operands[0];
        callee->member = Identifier(op, loc);
        callee->type = types.overloads();
        resolved[callee] = member.functions[0];
        call->callee = callee;
        call->args = m_context.copy(operands.data() + 1, operands.size() - 1);
        callArgs.assign(argTypes.begin() + 1, argTypes.end());
        chosen = &member;
    } else {
        auto* callee = m_context.make<NameExpr>();
        callee->span = expr->span;
        callee->name = Identifier(op, loc);
        callee->type = types.overloads();
        call->callee = callee;
        call->args = m_context.copy(operands.data(), operands.size());
        callArgs = argTypes;
        chosen = &free;
    }
    operatorCalls[expr] = call;
    Type* t = callFunctions(call, *chosen, callArgs);
    call->type = t;
    return t;
}

void Checker::checkOperatorDecl(FuncDecl* fn) {
    std::string_view op = fn->name.text();
    if (op == "()" || op == "[]") return;
    // Operands each operator takes: unary only, binary only, or both (`-a` and `a - b`).
    uint32_t least = 2, most = 2;
    if (op == "!" || op == "~" || op == "++" || op == "--") least = most = 1;
    else if (op == "+" || op == "-") least = 1;
    const bool instance = isMemberOfType(fn) && !fn->modifiers.has(ModifierKind::Static);
    const uint32_t have = uint32_t(fn->params.size()) + (instance ? 1 : 0);
    if (have >= least && have <= most) return;
    std::string counts = least == most ? std::to_string(least) : std::to_string(least) + " or " + std::to_string(most);
    error(DiagCode::OperatorParameterCount, nameSpan(fn),
          "operator " + quoted(op) + " takes " + counts + (most == 1 ? " operand" : " operands") + ", but this declaration has " +
              std::to_string(have) + (instance ? " (its first operand is 'this')" : ""));
}

}  // namespace facet::compiler::sema
