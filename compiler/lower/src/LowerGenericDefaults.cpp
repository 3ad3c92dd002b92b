// `T t;` and `T()` where T : IDefaultInitializable: Slang runs the default initializer of whatever type T is
// (a struct's `__init()`, its field defaults; zero for a builtin type). The lowering cannot know T, so it
// emits a Construct typed T without operands, and, once per module that has one, every struct's default
// value as a function (`S_default()`, generic over the struct's own parameters); specialization replaces
// the Construct with a call of the concrete struct's function or with the builtin type's zero
// (passes/Specialize.cpp).
#include "LowererImpl.h"

namespace facet::compiler::lower {

ir::Expr* Lowerer::genericDefault(Type* type, SourceLoc loc) {
    m_usesGenericDefaults = true;
    ir::Expr* e = m_module->newExpr(ExprOp::Construct, type, loc);
    e->index = ir::kDefaultOfTypeParameter;
    return e;
}

void Lowerer::buildDefaultInitializers() {
    if (!m_usesGenericDefaults) return;
    std::vector<std::pair<const Decl*, ir::StructDef*>> structs(m_module->structOf.begin(), m_module->structOf.end());
    for (auto [decl, def] : structs) {
        if (!def || !def->decl) continue;
        auto* structDecl = const_cast<StructDecl*>(def->decl);
        ir::Function* f = m_module->newFunction();
        f->name = "default";
        f->qualifiedName = def->name + ".default";
        f->owner = structDecl;
        f->generics = def->generics;
        std::vector<GenericArg> args;
        for (const ir::GenericParam& g : def->generics) {
            GenericArg a;
            if (g.isValue) a.value = IntVal::ofParam(static_cast<const GenericValueParamDecl*>(g.decl));
            else a.type = m_types.genericParam(const_cast<GenericTypeParamDecl*>(static_cast<const GenericTypeParamDecl*>(g.decl)));
            args.push_back(a);
        }
        Type* self = m_types.declType(TypeKind::Struct, structDecl, std::move(args));
        f->result = self;
        const SourceLoc loc = structDecl->span.begin;
        // The body is lowered as if inside the struct (its field defaults may name its parameters).
        ir::Function* saved = m_function;
        m_function = f;
        ir::Stmt* ret = m_module->newStmt(StmtOp::Return, loc);
        ret->expr = defaultValue(self, loc);
        m_function = saved;
        ir::Stmt* body = m_module->newStmt(StmtOp::Block, loc);
        body->children.push_back(ret);
        f->body = body;
        m_module->functions.push_back(f);
        m_module->defaultInitOf[decl] = f;
    }
}

}  // namespace facet::compiler::lower

namespace facet::compiler::lower {

ir::Expr* Lowerer::lowerIntVal(const IntVal& v, Type* type, SourceLoc loc) {
    auto binary = [&](BinaryOp op, ir::Expr* a, ir::Expr* b, Type* t) {
        ir::Expr* e = m_module->newExpr(ExprOp::Binary, t, loc);
        e->binaryOp = op;
        e->operands = {a, b};
        return e;
    };
    if (v.kind == IntVal::Kind::Param) {
        ir::Expr* e = m_module->newExpr(ExprOp::GenericValue, type, loc);
        e->decl = v.param;
        if (v.scale != 1) e = binary(BinaryOp::Mul, constInt(v.scale, type, loc), e, type);
        if (v.value != 0) e = binary(BinaryOp::Add, e, constInt(v.value, type, loc), type);
        return e;
    }
    if (v.kind != IntVal::Kind::Expr) return constInt(v.isConst() ? v.value : 0, type, loc);
    using Op = IntExpr::Op;
    const IntExpr& x = *v.expr;
    Type* boolType = m_types.boolType();
    auto asBool = [&](const IntVal& operand) { return binary(BinaryOp::NotEqual, lowerIntVal(operand, type, loc), constInt(0, type, loc), boolType); };
    auto fromBool = [&](ir::Expr* b) {
        ir::Expr* e = m_module->newExpr(ExprOp::Select, type, loc);
        e->operands = {b, constInt(1, type, loc), constInt(0, type, loc)};
        return e;
    };
    switch (x.op) {
        case Op::Neg:
        case Op::BitNot: {
            ir::Expr* e = m_module->newExpr(ExprOp::Unary, type, loc);
            e->unaryOp = x.op == Op::Neg ? UnaryOp::Minus : UnaryOp::BitNot;
            e->operands = {lowerIntVal(x.a, type, loc)};
            return e;
        }
        case Op::Not: return fromBool(binary(BinaryOp::Equal, lowerIntVal(x.a, type, loc), constInt(0, type, loc), boolType));
        case Op::Select: {
            ir::Expr* e = m_module->newExpr(ExprOp::Select, type, loc);
            e->operands = {asBool(x.a), lowerIntVal(x.b, type, loc), lowerIntVal(x.c, type, loc)};
            return e;
        }
        case Op::LogicalAnd:
        case Op::LogicalOr:
            return fromBool(binary(x.op == Op::LogicalAnd ? BinaryOp::LogicalAnd : BinaryOp::LogicalOr, asBool(x.a), asBool(x.b), boolType));
        default: break;
    }
    static constexpr BinaryOp kBinary[] = {BinaryOp::Add,    BinaryOp::Sub,       BinaryOp::Mul,     BinaryOp::Div,
                                           BinaryOp::Mod,    BinaryOp::Shl,       BinaryOp::Shr,     BinaryOp::BitAnd,
                                           BinaryOp::BitOr,  BinaryOp::BitXor,    BinaryOp::Less,    BinaryOp::LessEqual,
                                           BinaryOp::Greater, BinaryOp::GreaterEqual, BinaryOp::Equal, BinaryOp::NotEqual};
    const BinaryOp op = kBinary[unsigned(x.op)];
    const bool comparison = x.op >= Op::Less;
    ir::Expr* e = binary(op, lowerIntVal(x.a, type, loc), lowerIntVal(x.b, type, loc), comparison ? boolType : type);
    return comparison ? fromBool(e) : e;
}

}  // namespace facet::compiler::lower
