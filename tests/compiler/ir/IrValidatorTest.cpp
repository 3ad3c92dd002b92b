// The IR validator on hand-built modules: each broken invariant is reported, a valid module passes.
#include <gtest/gtest.h>

#include "facet/compiler/ir/IrValidator.h"

namespace facet::compiler::ir {
namespace {

struct Fixture {
    ast::TypeContext types;
    Module module;
    Function* f = nullptr;

    Fixture() {
        f = module.newFunction();
        f->name = f->qualifiedName = "f";
        f->result = types.floatType();
        f->params.push_back(Param{"x", types.floatType()});
        module.functions.push_back(f);
        f->body = module.newStmt(StmtOp::Block, {});
    }
    Expr* param() {
        Expr* e = module.newExpr(ExprOp::ParamRef, types.floatType(), {});
        e->index = 0;
        return e;
    }
    Expr* one(Type* type) {
        Expr* e = module.newExpr(ExprOp::ConstFloat, type, {});
        e->floatValue = 1;
        return e;
    }
    void add(Stmt* s) { f->body->children.push_back(s); }
    void ret(Expr* e) {
        Stmt* s = module.newStmt(StmtOp::Return, {});
        s->expr = e;
        add(s);
    }
    std::string problems(bool specialized = false) {
        ValidateOptions o;
        o.requireSpecialized = specialized;
        std::string all;
        for (const std::string& p : validateModule(module, o)) all += p + "\n";
        return all;
    }
};

TEST(IrValidator, AcceptsAValidFunction) {
    Fixture t;
    Expr* sum = t.module.newExpr(ExprOp::Binary, t.types.floatType(), {});
    sum->binaryOp = ast::BinaryOp::Add;
    sum->operands = {t.param(), t.one(t.types.floatType())};
    t.ret(sum);
    EXPECT_EQ(t.problems(true), "");
}

TEST(IrValidator, ReportsMismatchedArithmetic) {
    Fixture t;
    Expr* sum = t.module.newExpr(ExprOp::Binary, t.types.floatType(), {});
    sum->binaryOp = ast::BinaryOp::Add;
    sum->operands = {t.param(), t.one(t.types.vector(ast::ScalarKind::Float, 3))};
    t.ret(sum);
    EXPECT_NE(t.problems().find("arithmetic on operands of different types"), std::string::npos);
}

TEST(IrValidator, ReportsAssignmentToAValue) {
    Fixture t;
    Stmt* s = t.module.newStmt(StmtOp::Eval, {});
    s->expr = t.module.newExpr(ExprOp::Assign, t.types.floatType(), {});
    s->expr->operands = {t.one(t.types.floatType()), t.param()};
    t.add(s);
    t.ret(t.param());
    EXPECT_NE(t.problems().find("not an l-value"), std::string::npos) << t.problems();
}

TEST(IrValidator, ReportsReturnOfTheWrongType) {
    Fixture t;
    t.ret(t.one(t.types.intType()));
    EXPECT_NE(t.problems().find("return value type differs"), std::string::npos);
}

TEST(IrValidator, ReportsBreakOutsideALoop) {
    Fixture t;
    t.add(t.module.newStmt(StmtOp::Break, {}));
    t.ret(t.param());
    EXPECT_NE(t.problems().find("break outside a loop or switch"), std::string::npos);
}

TEST(IrValidator, ReportsGenericLeftoversOnlyWhenSpecializedIsRequired) {
    Fixture t;
    ast::GenericValueParamDecl n;
    Expr* v = t.module.newExpr(ExprOp::GenericValue, t.types.intType(), {});
    v->decl = &n;
    Expr* c = t.module.newExpr(ExprOp::Convert, t.types.floatType(), {});
    c->operands = {v};
    t.ret(c);
    EXPECT_EQ(t.problems(false), "");
    EXPECT_NE(t.problems(true).find("still generic after specialization"), std::string::npos);
}

TEST(IrValidator, ReportsACallWithTheWrongArgumentCount) {
    Fixture t;
    Expr* call = t.module.newExpr(ExprOp::Call, t.types.floatType(), {});
    call->callee = t.f;
    t.ret(call);
    EXPECT_NE(t.problems().find("call with 0 arguments to a function of 1"), std::string::npos);
}

}  // namespace
}  // namespace facet::compiler::ir
