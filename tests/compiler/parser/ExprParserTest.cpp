// Expressions: HLSL precedence and associativity, unary and postfix operators, casts, calls, members,
// generic applications and literals.
#include <gtest/gtest.h>

#include "ParserTestUtil.h"

namespace facet::compiler::test {
namespace {

TEST(ExprParser, BinaryPrecedenceFollowsHlsl) {
    EXPECT_EQ(sx("a + b * c"), "(+ a (* b c))");
    EXPECT_EQ(sx("a * b + c"), "(+ (* a b) c)");
    EXPECT_EQ(sx("a - b % c / d"), "(- a (/ (% b c) d))");
    EXPECT_EQ(sx("a << b + c"), "(<< a (+ b c))");
    EXPECT_EQ(sx("a < b << c"), "(< a (<< b c))");
    EXPECT_EQ(sx("a == b < c"), "(== a (< b c))");
    EXPECT_EQ(sx("a & b == c"), "(& a (== b c))");
    EXPECT_EQ(sx("a ^ b & c"), "(^ a (& b c))");
    EXPECT_EQ(sx("a | b ^ c"), "(| a (^ b c))");
    EXPECT_EQ(sx("a && b | c"), "(&& a (| b c))");
    EXPECT_EQ(sx("a || b && c"), "(|| a (&& b c))");
    EXPECT_EQ(sx("a || b ? c : d"), "(? (|| a b) c d)");
    EXPECT_EQ(sx("a = b ? c : d"), "(= a (? b c d))");
    EXPECT_EQ(sx("a = b, c = d"), "(, (= a b) (= c d))");
    EXPECT_EQ(sx("a >= b != c <= d"), "(!= (>= a b) (<= c d))");
    EXPECT_EQ(sx("a >> b > c"), "(> (>> a b) c)");
}

TEST(ExprParser, AssociativityLeftForBinaryRightForAssignmentAndConditional) {
    EXPECT_EQ(sx("a - b - c"), "(- (- a b) c)");
    EXPECT_EQ(sx("a / b * c"), "(* (/ a b) c)");
    EXPECT_EQ(sx("a = b = c"), "(= a (= b c))");
    EXPECT_EQ(sx("a += b -= c"), "(+= a (-= b c))");
    EXPECT_EQ(sx("a ? b : c ? d : e"), "(? a b (? c d e))");
    EXPECT_EQ(sx("a ? b = 1 : c"), "(? a (= b 1) c)");
}

TEST(ExprParser, EveryCompoundAssignment) {
    EXPECT_EQ(sx("a *= b /= c %= d"), "(*= a (/= b (%= c d)))");
    EXPECT_EQ(sx("a <<= b >>= c"), "(<<= a (>>= b c))");
    EXPECT_EQ(sx("a &= b |= c ^= d"), "(&= a (|= b (^= c d)))");
}

TEST(ExprParser, UnaryAndPostfixOperators) {
    EXPECT_EQ(sx("-a"), "(- a)");
    EXPECT_EQ(sx("+a"), "(+ a)");
    EXPECT_EQ(sx("!~a"), "(! (~ a))");
    EXPECT_EQ(sx("- -a"), "(- (- a))");
    EXPECT_EQ(sx("++a"), "(++ a)");
    EXPECT_EQ(sx("--a"), "(-- a)");
    EXPECT_EQ(sx("a++"), "(post++ a)");
    EXPECT_EQ(sx("a--"), "(post-- a)");
    EXPECT_EQ(sx("-a.b++"), "(- (post++ (. a b)))");
    EXPECT_EQ(sx("-a * b"), "(* (- a) b)");
    EXPECT_EQ(sx("a++ + ++b"), "(+ (post++ a) (++ b))");
}

TEST(ExprParser, CastsWhenWhatFollowsCanOnlyBeAnOperand) {
    EXPECT_EQ(sx("(float3)x"), "(cast float3 x)");
    EXPECT_EQ(sx("(T)x"), "(cast T x)");
    EXPECT_EQ(sx("(T)1"), "(cast T 1)");
    EXPECT_EQ(sx("(T)!x"), "(cast T (! x))");
    EXPECT_EQ(sx("(float)-1"), "(cast float (- 1))");
    EXPECT_EQ(sx("(uint)(x)"), "(cast uint (paren x))");
    EXPECT_EQ(sx("(vector<float, 3>)v"), "(cast (generic vector float 3) v)");
    EXPECT_EQ(sx("(M.Pattern)p"), "(cast (. M Pattern) p)");
    EXPECT_EQ(sx("(ns::T)x"), "(cast (:: ns T) x)");
    EXPECT_EQ(sx("(T)x.y"), "(cast T (. x y))");
    EXPECT_EQ(sx("(T)x * y"), "(* (cast T x) y)");
    EXPECT_EQ(sx("(T) -x"), "(cast T (- x))");
}

TEST(ExprParser, ParenthesesThatAreNotCasts) {
    EXPECT_EQ(sx("(a) - b"), "(- (paren a) b)");
    EXPECT_EQ(sx("(a)-b"), "(- (paren a) b)");
    EXPECT_EQ(sx("(a + b) * c"), "(* (paren (+ a b)) c)");
    EXPECT_EQ(sx("(f)(x)"), "(call (paren f) x)");
    EXPECT_EQ(sx("(a).b"), "(. (paren a) b)");
    EXPECT_EQ(sx("(1)"), "(paren 1)");
    EXPECT_EQ(sx("(a)[0]"), "(index (paren a) 0)");
}

TEST(ExprParser, CallsConstructorsMembersSwizzlesIndexing) {
    EXPECT_EQ(sx("f()"), "(call f)");
    EXPECT_EQ(sx("f(a, b + c)"), "(call f a (+ b c))");
    EXPECT_EQ(sx("float3(1, 2, 3)"), "(call float3 1 2 3)");
    EXPECT_EQ(sx("v.xyz"), "(. v xyz)");
    EXPECT_EQ(sx("a.b.c()"), "(call (. (. a b) c))");
    EXPECT_EQ(sx("tex.Sample(s, uv).rgb"), "(. (call (. tex Sample) s uv) rgb)");
    EXPECT_EQ(sx("a[i][j]"), "(index (index a i) j)");
    EXPECT_EQ(sx("lights[i].illuminate(b, g, w)"), "(call (. (index lights i) illuminate) b g w)");
    EXPECT_EQ(sx("ns::f(1)"), "(call (:: ns f) 1)");
    EXPECT_EQ(sx("A::B::c"), "(:: (:: A B) c)");
    EXPECT_EQ(sx("this.x"), "(. this x)");
    EXPECT_EQ(sx("This.create()"), "(call (. This create))");
    EXPECT_EQ(sx("f(a, (b, c))"), "(call f a (paren (, b c)))");
}

TEST(ExprParser, GenericApplicationsInExpressions) {
    EXPECT_EQ(sx("f<T>(x)"), "(call (generic f T) x)");
    EXPECT_EQ(sx("LightArray<PointLight, 4>::count"), "(:: (generic LightArray PointLight 4) count)");
    EXPECT_EQ(sx("vector<float, 3>(1, 2, 3)"), "(call (generic vector float 3) 1 2 3)");
    EXPECT_EQ(sx("reinterpret<float4>(v)"), "(call (generic reinterpret float4) v)");
    EXPECT_EQ(sx("a.f<T>(x)"), "(call (generic (. a f) T) x)");
    EXPECT_EQ(sx("f<vector<float, 2>>(x)"), "(call (generic f (generic vector float 2)) x)");
    EXPECT_EQ(sx("f<A<B<C>>>(x)"), "(call (generic f (generic A (generic B C))) x)");
    EXPECT_EQ(sx("f<N + 1>(x)"), "(call (generic f (+ N 1)) x)");
    EXPECT_EQ(sx("f<(a > b)>(x)"), "(call (generic f (paren (> a b))) x)");
}

TEST(ExprParser, ComparisonsThatLookLikeGenerics) {
    EXPECT_EQ(sx("a < b"), "(< a b)");
    EXPECT_EQ(sx("a < b && c > d"), "(&& (< a b) (> c d))");
    EXPECT_EQ(sx("a < b > c"), "(> (< a b) c)");
    EXPECT_EQ(sx("i < n && j < m"), "(&& (< i n) (< j m))");
    EXPECT_EQ(sx("a < b == c > d"), "(== (< a b) (> c d))");
    EXPECT_EQ(sx("x < y ? 1 : 2"), "(? (< x y) 1 2)");
    EXPECT_EQ(sx("(a < b) > c"), "(> (paren (< a b)) c)");
    // `>>` after `n` could close `i<n` with a '>' to spare; at the outermost level that cannot be meant.
    EXPECT_EQ(sx("i < n >> 1"), "(< i (>> n 1))");
    EXPECT_EQ(sx("i < n >> 1 && j > 0"), "(&& (< i (>> n 1)) (> j 0))");
    EXPECT_EQ(sx("f<g<h>>(x) < n >> 2"), "(< (call (generic f (generic g h)) x) (>> n 2))");
}

TEST(ExprParser, IsAndAsTakeATypeAtRelationalPrecedence) {
    ParsedExpr is("a + b is T && c");
    auto* conj = is.expr->as<ast::BinaryExpr>();
    ASSERT_NE(conj, nullptr) << is.shape();
    auto* test = conj->lhs->as<ast::TypeTestExpr>();
    ASSERT_NE(test, nullptr) << is.shape();
    EXPECT_FALSE(test->isAs);
    EXPECT_EQ(sexpr(test->value), "(+ a b)");
    EXPECT_EQ(sexpr(test->targetType), "T");
    ParsedExpr as("foo as Pair<int, float>");
    auto* cast = as.expr->as<ast::TypeTestExpr>();
    ASSERT_NE(cast, nullptr);
    EXPECT_TRUE(cast->isAs);
    EXPECT_EQ(sexpr(cast->targetType), "(generic Pair int float)");
    EXPECT_TRUE(as.diagnostics.diagnostics().empty());
}

TEST(ExprParser, LiteralsWithSuffixes) {
    ParsedExpr p("0x1Fu + 42 + 7ul + 010 + 1.5f + .5 + 2.h + 1e-3 + 1f + true + false");
    ASSERT_TRUE(p.diagnostics.diagnostics().empty()) << p.diags();
    std::vector<const ast::Expr*> leaves;
    const ast::Expr* e = p.expr;
    while (auto* b = e->as<ast::BinaryExpr>()) {
        leaves.insert(leaves.begin(), b->rhs);
        e = b->lhs;
    }
    leaves.insert(leaves.begin(), e);
    ASSERT_EQ(leaves.size(), 11u);
    auto* hex = leaves[0]->as<ast::IntLiteralExpr>();
    ASSERT_NE(hex, nullptr);
    EXPECT_EQ(hex->value, 31u);
    EXPECT_EQ(hex->suffix(), "u");
    EXPECT_EQ(leaves[1]->as<ast::IntLiteralExpr>()->value, 42u);
    EXPECT_EQ(leaves[1]->as<ast::IntLiteralExpr>()->suffix(), "");
    EXPECT_EQ(leaves[2]->as<ast::IntLiteralExpr>()->suffix(), "ul");
    EXPECT_EQ(leaves[3]->as<ast::IntLiteralExpr>()->value, 8u);  // octal, as in C
    auto* f = leaves[4]->as<ast::FloatLiteralExpr>();
    ASSERT_NE(f, nullptr);
    EXPECT_EQ(f->value, 1.5);
    EXPECT_EQ(f->suffix, 'f');
    EXPECT_EQ(leaves[5]->as<ast::FloatLiteralExpr>()->value, 0.5);
    EXPECT_EQ(leaves[6]->as<ast::FloatLiteralExpr>()->suffix, 'h');
    EXPECT_EQ(leaves[6]->as<ast::FloatLiteralExpr>()->value, 2.0);
    EXPECT_DOUBLE_EQ(leaves[7]->as<ast::FloatLiteralExpr>()->value, 1e-3);
    EXPECT_EQ(leaves[8]->as<ast::FloatLiteralExpr>()->value, 1.0);
    EXPECT_TRUE(leaves[9]->as<ast::BoolLiteralExpr>()->value);
    EXPECT_FALSE(leaves[10]->as<ast::BoolLiteralExpr>()->value);
}

TEST(ExprParser, LargestIntegerLiteralFitsAndTheNextDoesNot) {
    ParsedExpr max("18446744073709551615");
    EXPECT_EQ(max.expr->as<ast::IntLiteralExpr>()->value, 18446744073709551615ull);
    EXPECT_TRUE(max.diagnostics.diagnostics().empty());
    ParsedExpr over("18446744073709551616");
    ASSERT_EQ(over.diagnostics.diagnostics().size(), 1u);
    EXPECT_EQ(over.diagnostics.diagnostics()[0].code, DiagCode::IntegerLiteralTooLarge);
}

TEST(ExprParser, StringsConcatenateAndCharactersAreIntegers) {
    ParsedExpr s("f(\"a\" \"b\", 'c')");
    ASSERT_TRUE(s.diagnostics.diagnostics().empty()) << s.diags();
    auto* call = s.expr->as<ast::CallExpr>();
    ASSERT_NE(call, nullptr);
    auto* str = call->args[0]->as<ast::StringLiteralExpr>();
    ASSERT_NE(str, nullptr);
    ASSERT_EQ(str->pieces.size(), 2u);
    EXPECT_EQ(str->pieces[1], "\"b\"");
    EXPECT_EQ(call->args[1]->as<ast::IntLiteralExpr>()->value, uint64_t('c'));
}

TEST(ExprParser, InitializerListsNestAndAllowATrailingComma) {
    EXPECT_EQ(sx("{1, {2, 3}, }"), "{init 1 {init 2 3}}");
    EXPECT_EQ(sx("{}"), "{init}");
}

TEST(ExprParser, SpansCoverTheWholeExpression) {
    ParsedExpr p("foo(a, b) + c[1]");
    auto* sum = p.expr->as<ast::BinaryExpr>();
    ASSERT_NE(sum, nullptr);
    EXPECT_EQ(sum->span.length, 16u);
    EXPECT_EQ(sum->lhs->span.length, 9u);
    EXPECT_EQ(sum->rhs->span.length, 4u);
    EXPECT_EQ(sum->column, 1u);
    EXPECT_EQ(sum->rhs->column, 13u);
    EXPECT_EQ(sum->type, nullptr);  // the checker's slot is empty after parsing
}

TEST(ExprParser, AStandaloneExpressionMustUseEveryToken) {
    ParsedExpr p("a + b c");
    ASSERT_EQ(p.diagnostics.diagnostics().size(), 1u);
    EXPECT_EQ(p.diagnostics.diagnostics()[0].code, DiagCode::ExpectedToken);
    EXPECT_EQ(p.diagnostics.diagnostics()[0].message, "expected the end of the expression, found identifier 'c'");
    EXPECT_EQ(p.s(), "(+ a b)");
}

TEST(ExprParser, ReservedWordsAreNotExpressions) {
    ParsedExpr p("a + struct");
    ASSERT_EQ(p.diagnostics.diagnostics().size(), 1u);
    EXPECT_EQ(p.diagnostics.diagnostics()[0].code, DiagCode::ExpectedExpression);
    EXPECT_EQ(p.s(), "(+ a <error>)");
}

}  // namespace
}  // namespace facet::compiler::test
