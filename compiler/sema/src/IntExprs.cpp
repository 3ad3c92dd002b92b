// Compile-time integer expressions of generic value parameters (`N * M`, `N / 2 + 1`, `N << 1`, casts, `?:`):
// what Slang allows in array sizes, vector sizes and generic arguments. A constant expression folds; one affine
// in a single parameter stays an IntVal::Param (scale * N + value), which inference and shapes compare
// directly; anything else is an IntExpr interned here, so two equal expressions are one object and types
// built on them hash-cons as usual. Substitution folds them once their parameters are known.
#include <limits>

#include "facet/compiler/sema/Type.h"

namespace facet::compiler::ast {

namespace {

using Op = IntExpr::Op;

size_t mix(size_t h, size_t v) { return h ^ (v + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2)); }

size_t hashOf(size_t h, const IntVal& v) {
    h = mix(h, size_t(v.kind));
    h = mix(h, size_t(v.value));
    h = mix(h, size_t(v.scale));
    h = mix(h, reinterpret_cast<size_t>(v.expr));
    return mix(h, reinterpret_cast<size_t>(v.param));
}

bool isUnary(Op op) { return op == Op::Neg || op == Op::BitNot || op == Op::Not; }

/// Both constants: the value, with the wrapping 64-bit arithmetic of the constant folder. False for a
/// division or remainder by zero.
bool fold(Op op, int64_t x, int64_t y, int64_t& v) {
    const uint64_t ux = uint64_t(x), uy = uint64_t(y);
    const bool overflowingDivision = y == -1 && x == std::numeric_limits<int64_t>::min();
    switch (op) {
        case Op::Add: v = int64_t(ux + uy); return true;
        case Op::Sub: v = int64_t(ux - uy); return true;
        case Op::Mul: v = int64_t(ux * uy); return true;
        case Op::Div:
            if (y == 0) return false;
            v = overflowingDivision ? x : x / y;
            return true;
        case Op::Mod:
            if (y == 0) return false;
            v = overflowingDivision ? 0 : x % y;
            return true;
        case Op::Shl: v = (y < 0 || y > 62) ? 0 : int64_t(ux << y); return true;
        case Op::Shr: v = (y < 0 || y > 62) ? 0 : x >> y; return true;
        case Op::BitAnd: v = x & y; return true;
        case Op::BitOr: v = x | y; return true;
        case Op::BitXor: v = x ^ y; return true;
        case Op::Less: v = x < y; return true;
        case Op::LessEqual: v = x <= y; return true;
        case Op::Greater: v = x > y; return true;
        case Op::GreaterEqual: v = x >= y; return true;
        case Op::Equal: v = x == y; return true;
        case Op::NotEqual: v = x != y; return true;
        case Op::LogicalAnd: v = x != 0 && y != 0; return true;
        case Op::LogicalOr: v = x != 0 || y != 0; return true;
        case Op::Neg: v = int64_t(0 - ux); return true;
        case Op::BitNot: v = ~x; return true;
        case Op::Not: v = x == 0; return true;
        case Op::Select: return false;  // three operands: folded by the caller
    }
    return false;
}

/// `p` (affine: scale * N + value) combined with constant `k` when the result stays affine.
bool affine(Op op, const IntVal& p, int64_t k, bool constantOnLeft, IntVal& out) {
    const uint64_t uk = uint64_t(k);
    out = p;
    switch (op) {
        case Op::Add: out.value = int64_t(uint64_t(p.value) + uk); break;
        case Op::Sub:
            if (constantOnLeft) {  // k - (s*N + v) = (-s)*N + (k - v)
                out.scale = int64_t(0 - uint64_t(p.scale));
                out.value = int64_t(uk - uint64_t(p.value));
            } else {
                out.value = int64_t(uint64_t(p.value) - uk);
            }
            break;
        case Op::Mul:
            out.value = int64_t(uint64_t(p.value) * uk);
            out.scale = int64_t(uint64_t(p.scale) * uk);
            break;
        default: return false;
    }
    if (out.scale == 0) out = IntVal::constant(out.value);
    return true;
}

}  // namespace

size_t TypeContext::IntExprHash::operator()(const IntExpr* e) const {
    size_t h = size_t(e->op);
    h = hashOf(h, e->a);
    h = hashOf(h, e->b);
    return hashOf(h, e->c);
}

bool TypeContext::intOp(IntExpr::Op op, const IntVal& a, const IntVal& b, const IntVal& c, IntVal& out) {
    if (op == Op::Select) {
        if (a.isConst()) return out = a.value != 0 ? b : c, true;
    } else if (isUnary(op)) {
        if (a.isConst()) {
            int64_t v = 0;
            fold(op, a.value, 0, v);
            return out = IntVal::constant(v), true;
        }
        if (op == Op::Neg && a.kind == IntVal::Kind::Param)
            return affine(Op::Mul, a, -1, false, out);
    } else {
        if (a.isConst() && b.isConst()) {
            int64_t v = 0;
            if (!fold(op, a.value, b.value, v)) return false;
            return out = IntVal::constant(v), true;
        }
        // The identities, so that `N * M` substituted for a plain K is `N * M` itself (one object).
        const bool identityRight = b.isConst() && ((b.value == 0 && (op == Op::Add || op == Op::Sub || op == Op::BitOr ||
                                                                     op == Op::BitXor || op == Op::Shl || op == Op::Shr)) ||
                                                   (b.value == 1 && (op == Op::Mul || op == Op::Div)));
        if (identityRight) return out = a, true;
        const bool identityLeft = a.isConst() && ((a.value == 0 && (op == Op::Add || op == Op::BitOr || op == Op::BitXor)) ||
                                                  (a.value == 1 && op == Op::Mul));
        if (identityLeft) return out = b, true;
        if (a.kind == IntVal::Kind::Param && b.isConst() && affine(op, a, b.value, false, out)) return true;
        if (b.kind == IntVal::Kind::Param && a.isConst() && affine(op, b, a.value, true, out)) return true;
    }
    IntExpr key;
    key.op = op;
    key.a = a;
    if (!isUnary(op)) key.b = b;
    if (op == Op::Select) key.c = c;
    auto it = m_intExprSet.find(&key);
    const IntExpr* e = nullptr;
    if (it != m_intExprSet.end()) {
        e = *it;
    } else {
        e = &m_intExprs.emplace_back(key);
        m_intExprSet.insert(e);
    }
    out = IntVal{};
    out.kind = IntVal::Kind::Expr;
    out.expr = e;
    return true;
}

IntVal TypeContext::substituteInt(const IntVal& v, const Substitution& subst) {
    if (v.kind == IntVal::Kind::Param) {
        const GenericArg* arg = subst.find(v.param);
        if (!arg || arg->value.kind == IntVal::Kind::None) return v;
        if (arg->value.kind != IntVal::Kind::Expr) return v.applied(arg->value);
        if (v.isPlainParam()) return arg->value;
        // scale * (an expression) + value.
        IntVal scaled, result;
        if (!intOp(Op::Mul, arg->value, IntVal::constant(v.scale), {}, scaled) ||
            !intOp(Op::Add, scaled, IntVal::constant(v.value), {}, result))
            return v;
        return result;
    }
    if (v.kind != IntVal::Kind::Expr) return v;
    const IntExpr& e = *v.expr;
    IntVal a = substituteInt(e.a, subst), b = substituteInt(e.b, subst), c = substituteInt(e.c, subst);
    IntVal out;
    return intOp(e.op, a, b, c, out) ? out : v;  // a division by zero stays unfolded: not a concrete size
}

}  // namespace facet::compiler::ast
