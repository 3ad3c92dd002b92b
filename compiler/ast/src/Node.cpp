#include "facet/compiler/ast/Decl.h"

namespace facet::compiler::ast {

// The abstract families are ranges of AstNodes.def; these catch a reordering that would break classof.
static_assert(NodeKind::ModuleDecl < NodeKind::EnumDecl && NodeKind::StructDecl > NodeKind::CBufferDecl);
static_assert(unsigned(NodeKind::FuncDecl) == unsigned(NodeKind::EnumDecl) + 1);
static_assert(unsigned(NodeKind::ConstructorDecl) == unsigned(NodeKind::FuncDecl) + 1);
static_assert(unsigned(NodeKind::VarDecl) == unsigned(NodeKind::AccessorDecl) + 1);
static_assert(unsigned(NodeKind::ParamDecl) == unsigned(NodeKind::VarDecl) + 1);
static_assert(unsigned(NodeKind::BlockStmt) == unsigned(NodeKind::UsingDecl) + 1);
static_assert(unsigned(NodeKind::NameExpr) == unsigned(NodeKind::EmptyStmt) + 1);
static_assert(unsigned(NodeKind::Attribute) == unsigned(NodeKind::ErrorExpr) + 1);

std::string_view nodeKindName(NodeKind kind) {
    switch (kind) {
#define FACET_AST_NODE(name) \
    case NodeKind::name:     \
        return #name;
#include "facet/compiler/ast/AstNodes.def"
    }
    return "Node";
}

std::string_view unaryOpSpelling(UnaryOp op) {
    switch (op) {
        case UnaryOp::Plus:
            return "+";
        case UnaryOp::Minus:
            return "-";
        case UnaryOp::Not:
            return "!";
        case UnaryOp::BitNot:
            return "~";
        case UnaryOp::PreIncrement:
            return "++";
        case UnaryOp::PreDecrement:
            return "--";
        case UnaryOp::PostIncrement:
            return "post++";
        case UnaryOp::PostDecrement:
            return "post--";
    }
    return "?";
}

std::string_view binaryOpSpelling(BinaryOp op) {
    switch (op) {
        case BinaryOp::Mul:
            return "*";
        case BinaryOp::Div:
            return "/";
        case BinaryOp::Mod:
            return "%";
        case BinaryOp::Add:
            return "+";
        case BinaryOp::Sub:
            return "-";
        case BinaryOp::Shl:
            return "<<";
        case BinaryOp::Shr:
            return ">>";
        case BinaryOp::Less:
            return "<";
        case BinaryOp::Greater:
            return ">";
        case BinaryOp::LessEqual:
            return "<=";
        case BinaryOp::GreaterEqual:
            return ">=";
        case BinaryOp::Equal:
            return "==";
        case BinaryOp::NotEqual:
            return "!=";
        case BinaryOp::BitAnd:
            return "&";
        case BinaryOp::BitXor:
            return "^";
        case BinaryOp::BitOr:
            return "|";
        case BinaryOp::LogicalAnd:
            return "&&";
        case BinaryOp::LogicalOr:
            return "||";
        case BinaryOp::Comma:
            return ",";
    }
    return "?";
}

std::string_view assignOpSpelling(AssignOp op) {
    switch (op) {
        case AssignOp::Assign:
            return "=";
        case AssignOp::Add:
            return "+=";
        case AssignOp::Sub:
            return "-=";
        case AssignOp::Mul:
            return "*=";
        case AssignOp::Div:
            return "/=";
        case AssignOp::Mod:
            return "%=";
        case AssignOp::Shl:
            return "<<=";
        case AssignOp::Shr:
            return ">>=";
        case AssignOp::BitAnd:
            return "&=";
        case AssignOp::BitOr:
            return "|=";
        case AssignOp::BitXor:
            return "^=";
    }
    return "?";
}

std::string_view modifierSpelling(ModifierKind kind) {
    switch (kind) {
#define FACET_AST_MODIFIER_CASE(name, spelling) \
    case ModifierKind::name:                    \
        return spelling;
        FACET_AST_MODIFIERS(FACET_AST_MODIFIER_CASE)
#undef FACET_AST_MODIFIER_CASE
        case ModifierKind::Count:
            break;
    }
    return "?";
}

bool modifierFromSpelling(std::string_view word, ModifierKind& out) {
    // Cheap rejection first: every modifier is 2 to 16 lower-case letters, underscores included.
    if (word.size() < 2 || word.size() > 16 || !((word[0] >= 'a' && word[0] <= 'z') || word[0] == '_')) return false;
#define FACET_AST_MODIFIER_MATCH(name, spelling) \
    if (word == spelling) {                      \
        out = ModifierKind::name;                \
        return true;                             \
    }
    FACET_AST_MODIFIERS(FACET_AST_MODIFIER_MATCH)
#undef FACET_AST_MODIFIER_MATCH
    return false;
}

bool isParameterOnlyModifier(ModifierKind kind) { return kind >= ModifierKind::Point && kind <= ModifierKind::Payload; }

}  // namespace facet::compiler::ast
