#pragma once
// Expression nodes. Types are written as expressions, as in Slang, and resolved by the checker: `float3` is a
// NameExpr, `vector<float, 3>` a GenericAppExpr, `M.Pattern` a MemberExpr, `T[N]` (in a type position) an
// ArrayTypeExpr. Every expression has a `type` slot the checker fills (null after parsing).
#include "facet/compiler/ast/Node.h"

namespace facet::compiler::ast {

class Decl;

class Expr : public Node {
public:
    FACET_AST_FAMILY(NameExpr, ErrorExpr)
    /// Filled by the checker: the expression's type, or the type it denotes when it is a type expression.
    Type* type = nullptr;
    /// Filled by the checker: the declaration a name, member or call resolved to (null for builtins and
    /// other expressions). A slot rather than a side table: lookups in a map cost a measurable share of
    /// checking time on large modules.
    Decl* resolvedDecl = nullptr;
};

/// A use of a name: a variable, function, type or namespace, to be resolved by the checker.
class NameExpr : public Expr {
public:
    FACET_AST_CONCRETE(NameExpr)
    Identifier name;
};

/// `this`.
class ThisExpr : public Expr {
public:
    FACET_AST_CONCRETE(ThisExpr)
};

/// `This`, the conforming type inside an interface (or the enclosing type).
class ThisTypeExpr : public Expr {
public:
    FACET_AST_CONCRETE(ThisTypeExpr)
};

class IntLiteralExpr : public Expr {
public:
    FACET_AST_CONCRETE(IntLiteralExpr)
    std::string_view text;  // as written, with its suffix
    uint64_t value = 0;
    uint8_t suffixLength = 0;
    /// "u", "ul", "l" ... or empty.
    std::string_view suffix() const { return text.substr(text.size() - suffixLength); }
};

class FloatLiteralExpr : public Expr {
public:
    FACET_AST_CONCRETE(FloatLiteralExpr)
    std::string_view text;
    char suffix = 0;  // 'f', 'h', 'l' (lower case) or 0
    double value = 0;
};

class BoolLiteralExpr : public Expr {
public:
    FACET_AST_CONCRETE(BoolLiteralExpr)
    bool value = false;
};

/// One or more adjacent string literals, concatenated.
class StringLiteralExpr : public Expr {
public:
    FACET_AST_CONCRETE(StringLiteralExpr)
    ArenaSpan<std::string_view> pieces;  // each with its quotes, escapes as written
};

/// `(inner)`, kept so that printing and cast detection see what was written.
class ParenExpr : public Expr {
public:
    FACET_AST_CONCRETE(ParenExpr)
    Expr* inner = nullptr;
};

/// `{a, b, c}` (initialiser of a variable or a nested element of one).
class InitListExpr : public Expr {
public:
    FACET_AST_CONCRETE(InitListExpr)
    ArenaSpan<Expr*> elements;
    /// Filled by the checker for a list that initializes a struct. With constructors, the list is a call of
    /// one (`S s = {1, 2}` is `S(1, 2)`, Slang's rule): the call it stands for. Without, `elementsAreMembers`
    /// says whether the elements initialize the struct's members one to one (its base part first, missing
    /// trailing members from their defaults) or are read flat, C style, into its leaves.
    class CallExpr* construction = nullptr;
    bool elementsAreMembers = false;
};

/// `base.member`: a field, method, swizzle (`v.xyz`), or a member type (`M.Pattern`).
class MemberExpr : public Expr {
public:
    FACET_AST_CONCRETE(MemberExpr)
    Expr* base = nullptr;
    Identifier member;
};

/// `base::member`.
class StaticMemberExpr : public Expr {
public:
    FACET_AST_CONCRETE(StaticMemberExpr)
    Expr* base = nullptr;
    Identifier member;
};

/// `base[index]`; in an expression it may also denote an array type (`float[4]` as a generic argument).
class IndexExpr : public Expr {
public:
    FACET_AST_CONCRETE(IndexExpr)
    Expr* base = nullptr;
    Expr* index = nullptr;  // null for `base[]`
};

/// `callee(args)`: a call, or a construction when the callee is a type (`float3(1, 2, 3)`).
class CallExpr : public Expr {
public:
    FACET_AST_CONCRETE(CallExpr)
    Expr* callee = nullptr;
    ArenaSpan<Expr*> args;
};

/// `base<args>`: a generic applied to type or value arguments (`LightArray<PointLight, 4>`, `f<T>`).
class GenericAppExpr : public Expr {
public:
    FACET_AST_CONCRETE(GenericAppExpr)
    Expr* base = nullptr;
    ArenaSpan<Expr*> args;
    /// `unorm` / `snorm` written before argument i (`RWTexture2D<unorm float4>`): 2 bits per argument, 1 unorm,
    /// 2 snorm (the first 16 arguments).
    uint32_t argNorms = 0;
    uint32_t normOf(size_t i) const { return i < 16 ? (argNorms >> (2 * i)) & 3u : 0u; }
};

enum class UnaryOp : uint8_t { Plus, Minus, Not, BitNot, PreIncrement, PreDecrement, PostIncrement, PostDecrement };
std::string_view unaryOpSpelling(UnaryOp op);  // "-", "++" (PostIncrement prints as "post++")

class UnaryExpr : public Expr {
public:
    FACET_AST_CONCRETE(UnaryExpr)
    UnaryOp op = UnaryOp::Plus;
    Expr* operand = nullptr;
};

enum class BinaryOp : uint8_t {
    Mul,
    Div,
    Mod,
    Add,
    Sub,
    Shl,
    Shr,
    Less,
    Greater,
    LessEqual,
    GreaterEqual,
    Equal,
    NotEqual,
    BitAnd,
    BitXor,
    BitOr,
    LogicalAnd,
    LogicalOr,
    Comma
};
std::string_view binaryOpSpelling(BinaryOp op);

class BinaryExpr : public Expr {
public:
    FACET_AST_CONCRETE(BinaryExpr)
    BinaryOp op = BinaryOp::Add;
    Expr* lhs = nullptr;
    Expr* rhs = nullptr;
};

enum class AssignOp : uint8_t { Assign, Add, Sub, Mul, Div, Mod, Shl, Shr, BitAnd, BitOr, BitXor };
std::string_view assignOpSpelling(AssignOp op);

/// `lhs = rhs`, `lhs += rhs` ... (right-associative).
class AssignExpr : public Expr {
public:
    FACET_AST_CONCRETE(AssignExpr)
    AssignOp op = AssignOp::Assign;
    Expr* lhs = nullptr;
    Expr* rhs = nullptr;
};

/// `cond ? thenExpr : elseExpr`.
class ConditionalExpr : public Expr {
public:
    FACET_AST_CONCRETE(ConditionalExpr)
    Expr* condition = nullptr;
    Expr* thenExpr = nullptr;
    Expr* elseExpr = nullptr;
};

/// `(targetType) operand`.
class CastExpr : public Expr {
public:
    FACET_AST_CONCRETE(CastExpr)
    Expr* targetType = nullptr;
    Expr* operand = nullptr;
};

/// `value is T` (a test) or `value as T` (an Optional<T> downcast), at relational precedence.
class TypeTestExpr : public Expr {
public:
    FACET_AST_CONCRETE(TypeTestExpr)
    Expr* value = nullptr;
    Expr* targetType = nullptr;
    bool isAs = false;  // `as`; otherwise `is`
};

/// An array type in a type position: `T[N]`, or the declarator of `T x[N]` folded into x's type.
class ArrayTypeExpr : public Expr {
public:
    FACET_AST_CONCRETE(ArrayTypeExpr)
    Expr* element = nullptr;
    Expr* size = nullptr;  // null for an unsized array `T[]`
};

/// Stands where a required expression or type could not be parsed (the error is already reported), so a
/// later pass never meets a null child where one is required.
class ErrorExpr : public Expr {
public:
    FACET_AST_CONCRETE(ErrorExpr)
};

}  // namespace facet::compiler::ast
