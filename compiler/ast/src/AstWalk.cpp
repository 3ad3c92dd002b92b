#include "facet/compiler/ast/AstWalk.h"

#include <vector>

namespace facet::compiler::ast {

namespace {

using Visit = std::function<void(std::string_view, const Node&)>;

void one(const Visit& visit, std::string_view role, const Node* child) {
    if (child) visit(role, *child);
}

template <typename T>
void list(const Visit& visit, std::string_view role, ArenaSpan<T*> children) {
    for (T* child : children)
        if (child) visit(role, *child);
}

void declChildren(const Decl& decl, const Visit& visit) {
    list(visit, "", decl.attributes);
    switch (decl.kind) {
        case NodeKind::ModuleDecl:
        case NodeKind::NamespaceDecl:
            list(visit, "", static_cast<const ContainerDecl&>(decl).members);
            break;
        case NodeKind::CBufferDecl: {
            auto& d = static_cast<const CBufferDecl&>(decl);
            list(visit, "", d.semantics);
            list(visit, "", d.members);
            break;
        }
        case NodeKind::StructDecl:
        case NodeKind::InterfaceDecl:
        case NodeKind::EnumDecl: {
            auto& d = static_cast<const AggregateDecl&>(decl);
            one(visit, "", d.generics);
            list(visit, "base", d.bases);
            list(visit, "", d.members);
            break;
        }
        case NodeKind::ExtensionDecl: {
            auto& d = static_cast<const ExtensionDecl&>(decl);
            one(visit, "", d.generics);
            one(visit, "target", d.targetType);
            list(visit, "base", d.bases);
            list(visit, "", d.members);
            break;
        }
        case NodeKind::FuncDecl: {
            auto& d = static_cast<const FuncDecl&>(decl);
            one(visit, "result", d.returnType);
            one(visit, "", d.generics);
            list(visit, "", d.params);
            list(visit, "", d.semantics);
            one(visit, "body", d.body);
            break;
        }
        case NodeKind::ConstructorDecl:
        case NodeKind::AccessorDecl: {
            auto& d = static_cast<const CallableDecl&>(decl);
            one(visit, "", d.generics);
            list(visit, "", d.params);
            list(visit, "", d.semantics);
            one(visit, "body", d.body);
            break;
        }
        case NodeKind::SubscriptDecl: {
            auto& d = static_cast<const SubscriptDecl&>(decl);
            one(visit, "", d.generics);
            list(visit, "", d.params);
            one(visit, "result", d.returnType);
            list(visit, "", d.accessors);
            break;
        }
        case NodeKind::PropertyDecl: {
            auto& d = static_cast<const PropertyDecl&>(decl);
            one(visit, "type", d.typeExpr);
            list(visit, "", d.accessors);
            break;
        }
        case NodeKind::VarDecl:
        case NodeKind::ParamDecl: {
            auto& d = static_cast<const VarDeclBase&>(decl);
            one(visit, "type", d.typeExpr);
            list(visit, "", d.semantics);
            one(visit, d.kind == NodeKind::ParamDecl ? "default" : "init", d.init);
            break;
        }
        case NodeKind::EnumCaseDecl:
            one(visit, "value", static_cast<const EnumCaseDecl&>(decl).value);
            break;
        case NodeKind::TypeAliasDecl: {
            auto& d = static_cast<const TypeAliasDecl&>(decl);
            one(visit, "", d.generics);
            one(visit, "type", d.aliased);
            break;
        }
        case NodeKind::AssociatedTypeDecl: {
            auto& d = static_cast<const AssociatedTypeDecl&>(decl);
            list(visit, "bound", d.bounds);
            one(visit, "", d.whereClauses);
            break;
        }
        case NodeKind::GenericTypeParamDecl: {
            auto& d = static_cast<const GenericTypeParamDecl&>(decl);
            list(visit, "bound", d.bounds);
            one(visit, "default", d.defaultType);
            break;
        }
        case NodeKind::GenericValueParamDecl: {
            auto& d = static_cast<const GenericValueParamDecl&>(decl);
            one(visit, "type", d.typeExpr);
            one(visit, "default", d.defaultValue);
            break;
        }
        case NodeKind::GenericConstraintDecl: {
            auto& d = static_cast<const GenericConstraintDecl&>(decl);
            one(visit, "subject", d.subject);
            one(visit, "bound", d.bound);
            break;
        }
        default:
            break;  // module references have no child nodes
    }
}

void stmtChildren(const Stmt& stmt, const Visit& visit) {
    list(visit, "", stmt.attributes);
    switch (stmt.kind) {
        case NodeKind::BlockStmt:
            list(visit, "", static_cast<const BlockStmt&>(stmt).stmts);
            break;
        case NodeKind::DeclStmt:
            list(visit, "", static_cast<const DeclStmt&>(stmt).decls);
            break;
        case NodeKind::ExprStmt:
            one(visit, "", static_cast<const ExprStmt&>(stmt).expr);
            break;
        case NodeKind::IfStmt: {
            auto& s = static_cast<const IfStmt&>(stmt);
            one(visit, "let", s.binding);
            one(visit, "cond", s.condition);
            one(visit, "then", s.thenStmt);
            one(visit, "else", s.elseStmt);
            break;
        }
        case NodeKind::ForStmt: {
            auto& s = static_cast<const ForStmt&>(stmt);
            one(visit, "init", s.init);
            one(visit, "cond", s.condition);
            one(visit, "step", s.step);
            one(visit, "body", s.body);
            break;
        }
        case NodeKind::WhileStmt: {
            auto& s = static_cast<const WhileStmt&>(stmt);
            one(visit, "cond", s.condition);
            one(visit, "body", s.body);
            break;
        }
        case NodeKind::DoWhileStmt: {
            auto& s = static_cast<const DoWhileStmt&>(stmt);
            one(visit, "body", s.body);
            one(visit, "cond", s.condition);
            break;
        }
        case NodeKind::SwitchStmt: {
            auto& s = static_cast<const SwitchStmt&>(stmt);
            one(visit, "cond", s.condition);
            list(visit, "", s.cases);
            break;
        }
        case NodeKind::CaseStmt: {
            auto& s = static_cast<const CaseStmt&>(stmt);
            one(visit, "value", s.value);
            list(visit, "", s.body);
            break;
        }
        case NodeKind::ReturnStmt:
            one(visit, "", static_cast<const ReturnStmt&>(stmt).value);
            break;
        default:
            break;
    }
}

void exprChildren(const Expr& expr, const Visit& visit) {
    switch (expr.kind) {
        case NodeKind::ParenExpr:
            one(visit, "", static_cast<const ParenExpr&>(expr).inner);
            break;
        case NodeKind::InitListExpr:
            list(visit, "", static_cast<const InitListExpr&>(expr).elements);
            break;
        case NodeKind::MemberExpr:
            one(visit, "", static_cast<const MemberExpr&>(expr).base);
            break;
        case NodeKind::StaticMemberExpr:
            one(visit, "", static_cast<const StaticMemberExpr&>(expr).base);
            break;
        case NodeKind::IndexExpr: {
            auto& e = static_cast<const IndexExpr&>(expr);
            one(visit, "", e.base);
            one(visit, "index", e.index);
            break;
        }
        case NodeKind::CallExpr: {
            auto& e = static_cast<const CallExpr&>(expr);
            one(visit, "callee", e.callee);
            list(visit, "arg", e.args);
            break;
        }
        case NodeKind::GenericAppExpr: {
            auto& e = static_cast<const GenericAppExpr&>(expr);
            one(visit, "", e.base);
            list(visit, "arg", e.args);
            break;
        }
        case NodeKind::UnaryExpr:
            one(visit, "", static_cast<const UnaryExpr&>(expr).operand);
            break;
        case NodeKind::BinaryExpr: {
            auto& e = static_cast<const BinaryExpr&>(expr);
            one(visit, "", e.lhs);
            one(visit, "", e.rhs);
            break;
        }
        case NodeKind::AssignExpr: {
            auto& e = static_cast<const AssignExpr&>(expr);
            one(visit, "", e.lhs);
            one(visit, "", e.rhs);
            break;
        }
        case NodeKind::ConditionalExpr: {
            auto& e = static_cast<const ConditionalExpr&>(expr);
            one(visit, "", e.condition);
            one(visit, "", e.thenExpr);
            one(visit, "", e.elseExpr);
            break;
        }
        case NodeKind::CastExpr: {
            auto& e = static_cast<const CastExpr&>(expr);
            one(visit, "type", e.targetType);
            one(visit, "", e.operand);
            break;
        }
        case NodeKind::TypeTestExpr: {
            auto& e = static_cast<const TypeTestExpr&>(expr);
            one(visit, "", e.value);
            one(visit, "type", e.targetType);
            break;
        }
        case NodeKind::ArrayTypeExpr: {
            auto& e = static_cast<const ArrayTypeExpr&>(expr);
            one(visit, "element", e.element);
            one(visit, "size", e.size);
            break;
        }
        default:
            break;  // names and literals are leaves
    }
}

}  // namespace

void forEachChildWithRole(const Node& node, const Visit& visit) {
    if (auto* decl = node.as<Decl>()) return declChildren(*decl, visit);
    if (auto* stmt = node.as<Stmt>()) return stmtChildren(*stmt, visit);
    if (auto* expr = node.as<Expr>()) return exprChildren(*expr, visit);
    switch (node.kind) {
        case NodeKind::Attribute:
            list(visit, "", static_cast<const Attribute&>(node).args);
            break;
        case NodeKind::Semantic:
            one(visit, "width", static_cast<const Semantic&>(node).bitWidth);
            break;
        case NodeKind::GenericParamList: {
            auto& g = static_cast<const GenericParamList&>(node);
            list(visit, "", g.params);
            list(visit, "", g.constraints);
            break;
        }
        default:
            break;
    }
}

void forEachChild(const Node& node, const std::function<void(const Node&)>& visit) {
    forEachChildWithRole(node, [&](std::string_view, const Node& child) { visit(child); });
}

void forEachChild(Node& node, const std::function<void(Node&)>& visit) {
    // The tree is mutable through its owner; the const walk only avoids writing the switch twice.
    forEachChildWithRole(node, [&](std::string_view, const Node& child) { visit(const_cast<Node&>(child)); });
}

void walkPreorder(const Node& root, const std::function<void(const Node&)>& visit) {
    std::vector<const Node*> stack{&root};
    std::vector<const Node*> children;
    while (!stack.empty()) {
        const Node* node = stack.back();
        stack.pop_back();
        visit(*node);
        children.clear();
        forEachChild(*node, [&](const Node& child) { children.push_back(&child); });
        for (auto it = children.rbegin(); it != children.rend(); ++it) stack.push_back(*it);
    }
}

}  // namespace facet::compiler::ast
