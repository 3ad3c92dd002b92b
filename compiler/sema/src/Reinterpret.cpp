// `reinterpret<T>(value)` (Slang's user guide, "reinterpret<T> operation"): the bits of `value` as a `T` no
// smaller than it. Slang packs both types as sequences of 32-bit words, fields and components in order; for
// 32-bit fields that is exactly one word per scalar leaf. The checker expands the call into what a hand-written
// packer would be: each source leaf as a word (`asuint(v.a)`, `v.b.x` ...), each target leaf taken from its
// word (`asfloat(w)`, `asint(w)`, zero past the source's end), the target built flat from its leaves by an
// initializer list. Lowering lowers that expansion in place of the call.
#include "CheckerImpl.h"

namespace facet::compiler::sema {

namespace {

constexpr uint32_t kMaxLeaves = 4096;

Expr* unparen(Expr* e) {
    while (auto* p = e->as<ParenExpr>()) e = p->inner;
    return e;
}

/// A source expression that may be evaluated once per leaf with the same result: reads only, no calls.
bool readOnlyPath(const Expr* e) {
    switch (e->kind) {
        case NodeKind::NameExpr:
        case NodeKind::ThisExpr:
        case NodeKind::IntLiteralExpr:
        case NodeKind::FloatLiteralExpr:
        case NodeKind::BoolLiteralExpr:
            return true;
        case NodeKind::ParenExpr: return readOnlyPath(static_cast<const ParenExpr*>(e)->inner);
        case NodeKind::MemberExpr: return readOnlyPath(static_cast<const MemberExpr*>(e)->base);
        case NodeKind::StaticMemberExpr: return readOnlyPath(static_cast<const StaticMemberExpr*>(e)->base);
        case NodeKind::IndexExpr: {
            auto* i = static_cast<const IndexExpr*>(e);
            return i->index && readOnlyPath(i->base) && readOnlyPath(i->index);
        }
        case NodeKind::BinaryExpr: {
            auto* b = static_cast<const BinaryExpr*>(e);
            return readOnlyPath(b->lhs) && readOnlyPath(b->rhs);
        }
        case NodeKind::UnaryExpr: {
            auto* u = static_cast<const UnaryExpr*>(e);
            return u->op != UnaryOp::PreIncrement && u->op != UnaryOp::PreDecrement &&
                   u->op != UnaryOp::PostIncrement && u->op != UnaryOp::PostDecrement && readOnlyPath(u->operand);
        }
        default:
            return false;
    }
}

}  // namespace

Expr* Checker::reinterpretExpr(Expr* base, const char* member) {
    auto* m = m_context.make<MemberExpr>();
    m->span = base->span;
    m->base = base;
    m->member = Identifier(member, base->span.begin);
    return m;
}

Expr* Checker::reinterpretCall(const char* function, Expr* arg) {
    auto* name = m_context.make<NameExpr>();
    name->span = arg->span;
    name->name = Identifier(function, arg->span.begin);
    auto* call = m_context.make<CallExpr>();
    call->span = arg->span;
    call->callee = name;
    call->args = m_context.copy(&arg, 1);
    return call;
}

/// Flattens `type` into 32-bit leaves (with their access paths from `access` when it is not null). Returns
/// false after reporting E0345 for what cannot be translated exactly.
bool Checker::reinterpretLeaves(Type* type, Expr* access, std::vector<Leaf32>& out, const Node& at, uint32_t depth) {
    static const char* kComponents[] = {"x", "y", "z", "w"};
    auto fail = [&](const std::string& why) {
        error(DiagCode::ReinterpretUnsupported, at, "reinterpret of " + why + " is not supported");
        return false;
    };
    if (depth > 32 || out.size() > kMaxLeaves) return fail("a type this deep or this large");
    type = normalize(type);
    switch (type->kind) {
        case TypeKind::Scalar:
        case TypeKind::Vector: {
            ScalarKind k = type->scalar;
            if (k != ScalarKind::Int && k != ScalarKind::UInt && k != ScalarKind::Float)
                return fail("'" + typeName(type) + "' values (only 32-bit int, uint and float leaves are "
                            "translated exactly)");
            if (type->kind == TypeKind::Scalar) {
                out.push_back({k, access});
                return true;
            }
            if (type->hasSymbolicDims()) return fail("a vector of generic size");
            for (uint32_t i = 0; i < type->cols; ++i)
                out.push_back({k, access ? reinterpretExpr(access, kComponents[i]) : nullptr});
            return true;
        }
        case TypeKind::Array: {
            if (!type->count.isConst()) return fail("an array of unknown or generic size");
            for (int64_t i = 0; i < type->count.value; ++i) {
                Expr* element = nullptr;
                if (access) {
                    auto* lit = m_context.make<IntLiteralExpr>();
                    lit->span = access->span;
                    lit->text = "0";  // only printed ASTs read the text (they print the source, before this)
                    lit->value = uint64_t(i);
                    auto* index = m_context.make<IndexExpr>();
                    index->span = access->span;
                    index->base = access;
                    index->index = lit;
                    element = index;
                }
                if (!reinterpretLeaves(type->element, element, out, at, depth + 1)) return false;
            }
            return true;
        }
        case TypeKind::Struct: {
            auto* decl = static_cast<StructDecl*>(type->decl);
            resolveHeader(decl);
            for (Type* base : info(decl).bases)
                if (base->kind == TypeKind::Struct) return fail("a struct with a base struct");
            for (Decl* member : decl->members) {
                // Without an access path this is the target, built by a flat initializer list, which a
                // constructor would take instead.
                if (!access && member->is<ConstructorDecl>()) return fail("into a struct with constructors");
            }
            Substitution subst = genericSubst(decl->generics, type->args);
            subst.thisType = type;
            for (Decl* member : decl->members) {
                auto* var = member->as<VarDecl>();
                if (!var || var->modifiers.has(ModifierKind::Static)) continue;
                resolveHeader(var);
                Type* fieldType = substitute(info(var).type, subst);
                Expr* field = nullptr;
                if (access) {
                    auto* m = m_context.make<MemberExpr>();
                    m->span = access->span;
                    m->base = access;
                    m->member = var->name;
                    field = m;
                }
                if (!reinterpretLeaves(fieldType, field, out, at, depth + 1)) return false;
            }
            return true;
        }
        default:
            return fail("'" + typeName(type) + "' values");
    }
}

bool Checker::isReinterpretCall(const CallExpr* call) {
    auto* app = unparen(call->callee)->as<GenericAppExpr>();
    auto* name = app ? unparen(app->base)->as<NameExpr>() : nullptr;
    return name && name->name.text() == "reinterpret" && lookupName("reinterpret").empty();
}

Type* Checker::checkReinterpret(CallExpr* call) {
    auto* app = unparen(call->callee)->as<GenericAppExpr>();
    app->type = types.overloads();
    app->base->type = types.overloads();
    if (app->args.size() != 1 || call->args.size() != 1) {
        error(DiagCode::ReinterpretUnsupported, *call, "reinterpret<T>(value) takes one type argument and one value");
        for (Expr* a : app->args) typeSubtree(a);
        for (Expr* a : call->args) checkExpr(a);
        return types.errorType();
    }
    Type* to = resolveType(app->args[0]);
    Type* from = checkValue(call->args[0]);
    if (to->isError() || from->isError()) return types.errorType();
    std::vector<Leaf32> source, target;
    if (!readOnlyPath(call->args[0])) {
        error(DiagCode::ReinterpretUnsupported, *call->args[0],
              "reinterpret of a computed value (with calls or side effects) is not supported yet: store it in a "
              "variable and reinterpret the variable");
        return types.errorType();
    }
    if (!reinterpretLeaves(from, call->args[0], source, *call->args[0], 0)) return types.errorType();
    if (!reinterpretLeaves(to, nullptr, target, *app->args[0], 0)) return types.errorType();
    if (target.size() < source.size()) {
        error(DiagCode::ReinterpretUnsupported, *call,
              "reinterpret<" + typeName(to) + "> of a '" + typeName(from) + "': the target (" +
                  std::to_string(target.size() * 4) + " bytes) is smaller than the value (" +
                  std::to_string(source.size() * 4) + " bytes)");
        return types.errorType();
    }
    std::vector<Expr*> values;
    for (size_t i = 0; i < target.size(); ++i) {
        Expr* word;
        if (i < source.size()) {
            word = source[i].access;
            if (source[i].kind != ScalarKind::UInt) word = reinterpretCall("asuint", word);
        } else {
            auto* zero = m_context.make<IntLiteralExpr>();
            zero->span = call->span;
            zero->text = "0u";
            zero->suffixLength = 1;
            word = zero;
        }
        if (target[i].kind == ScalarKind::Int) word = reinterpretCall("asint", word);
        else if (target[i].kind == ScalarKind::Float) word = reinterpretCall("asfloat", word);
        values.push_back(word);
    }
    Expr* expansion;
    if (to->kind == TypeKind::Scalar) {
        expansion = values[0];
    } else {
        auto* list = m_context.make<InitListExpr>();
        list->span = call->span;
        list->elements = m_context.copy(values);
        expansion = list;
    }
    checkExprAs(expansion, to, "reinterpret");
    reinterpretExpansions[call] = expansion;
    return to;
}

}  // namespace facet::compiler::sema
