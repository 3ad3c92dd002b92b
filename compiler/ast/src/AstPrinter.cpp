#include "facet/compiler/ast/AstPrinter.h"

#include <vector>

#include "facet/compiler/ast/AstWalk.h"

namespace facet::compiler::ast {

namespace {

std::string joinPath(ArenaSpan<Identifier> path, std::string_view separator) {
    std::string out;
    for (const Identifier& part : path) {
        if (!out.empty()) out += separator;
        out += part.text();
    }
    return out;
}

void appendWord(std::string& out, std::string_view word) {
    if (word.empty()) return;
    out += ' ';
    out += word;
}

/// Kind-specific words after the kind name: the name, operator or literal, then flags.
void describe(const Node& node, std::string& out) {
    if (auto* decl = node.as<Decl>()) {
        appendWord(out, decl->name.text());
        switch (node.kind) {
            case NodeKind::StructDecl: {
                auto& d = static_cast<const StructDecl&>(node);
                if (d.isClass) appendWord(out, "(class)");
                if (!d.hasBody) appendWord(out, "(forward)");
                break;
            }
            case NodeKind::FuncDecl:
                if (static_cast<const FuncDecl&>(node).isOperator) appendWord(out, "(operator)");
                break;
            case NodeKind::InterfaceDecl:
            case NodeKind::ExtensionDecl:
                if (!static_cast<const AggregateDecl&>(node).hasBody) appendWord(out, "(forward)");
                break;
            case NodeKind::EnumDecl:
                if (static_cast<const EnumDecl&>(node).isClass) appendWord(out, "(class)");
                break;
            case NodeKind::CBufferDecl:
                if (static_cast<const CBufferDecl&>(node).isTBuffer) appendWord(out, "(tbuffer)");
                break;
            case NodeKind::TypeAliasDecl:
                if (static_cast<const TypeAliasDecl&>(node).typedefSyntax) appendWord(out, "(typedef)");
                break;
            case NodeKind::VarDecl: {
                VarSyntax syntax = static_cast<const VarDecl&>(node).syntax;
                if (syntax == VarSyntax::Let) appendWord(out, "(let)");
                if (syntax == VarSyntax::Var) appendWord(out, "(var)");
                break;
            }
            case NodeKind::ImportDecl:
            case NodeKind::ModuleNameDecl:
            case NodeKind::ImplementingDecl:
            case NodeKind::IncludeDecl:
            case NodeKind::UsingDecl: {
                auto& d = static_cast<const ModuleReferenceDecl&>(node);
                if (!d.fileName.empty())
                    appendWord(out, "\"" + std::string(d.fileName) + "\"");
                else
                    appendWord(out, joinPath(d.path, "."));
                if (auto* import = node.as<ImportDecl>(); import && import->legacySyntax) appendWord(out, "(__import)");
                break;
            }
            default:
                break;
        }
        if (!decl->modifiers.empty()) {
            out += " [";
            bool first = true;
            for (unsigned k = 0; k < unsigned(ModifierKind::Count); ++k) {
                if (!decl->modifiers.has(ModifierKind(k))) continue;
                if (!first) out += ' ';
                out += modifierSpelling(ModifierKind(k));
                first = false;
            }
            out += ']';
        }
        return;
    }
    switch (node.kind) {
        case NodeKind::NameExpr:
            appendWord(out, static_cast<const NameExpr&>(node).name.text());
            break;
        case NodeKind::MemberExpr:
            appendWord(out, "." + std::string(static_cast<const MemberExpr&>(node).member.text()));
            break;
        case NodeKind::StaticMemberExpr:
            appendWord(out, "::" + std::string(static_cast<const StaticMemberExpr&>(node).member.text()));
            break;
        case NodeKind::IntLiteralExpr:
            appendWord(out, static_cast<const IntLiteralExpr&>(node).text);
            break;
        case NodeKind::FloatLiteralExpr:
            appendWord(out, static_cast<const FloatLiteralExpr&>(node).text);
            break;
        case NodeKind::BoolLiteralExpr:
            appendWord(out, static_cast<const BoolLiteralExpr&>(node).value ? "true" : "false");
            break;
        case NodeKind::StringLiteralExpr:
            for (std::string_view piece : static_cast<const StringLiteralExpr&>(node).pieces) appendWord(out, piece);
            break;
        case NodeKind::UnaryExpr:
            appendWord(out, unaryOpSpelling(static_cast<const UnaryExpr&>(node).op));
            break;
        case NodeKind::BinaryExpr:
            appendWord(out, binaryOpSpelling(static_cast<const BinaryExpr&>(node).op));
            break;
        case NodeKind::AssignExpr:
            appendWord(out, assignOpSpelling(static_cast<const AssignExpr&>(node).op));
            break;
        case NodeKind::TypeTestExpr:
            appendWord(out, static_cast<const TypeTestExpr&>(node).isAs ? "as" : "is");
            break;
        case NodeKind::CaseStmt:
            if (static_cast<const CaseStmt&>(node).isDefault()) appendWord(out, "default");
            break;
        case NodeKind::Attribute: {
            auto& a = static_cast<const Attribute&>(node);
            appendWord(out, a.scope.empty() ? std::string(a.name.text())
                                            : std::string(a.scope.text()) + "::" + std::string(a.name.text()));
            break;
        }
        case NodeKind::Semantic: {
            auto& s = static_cast<const Semantic&>(node);
            switch (s.semanticKind) {
                case SemanticKind::Semantic:
                    appendWord(out, s.name.text());
                    break;
                case SemanticKind::Register:
                    appendWord(out, "register");
                    if (!s.profile.empty()) appendWord(out, "profile=" + std::string(s.profile.text()));
                    appendWord(out, s.name.text());
                    if (!s.space.empty()) appendWord(out, "space=" + std::string(s.space.text()));
                    break;
                case SemanticKind::PackOffset:
                    appendWord(out, "packoffset");
                    appendWord(out, std::string(s.name.text()) +
                                        (s.component.empty() ? "" : "." + std::string(s.component.text())));
                    break;
                case SemanticKind::BitField:
                    appendWord(out, "bitfield");
                    break;
            }
            break;
        }
        case NodeKind::GenericParamList:
            if (static_cast<const GenericParamList&>(node).prefixSyntax) appendWord(out, "(prefix)");
            break;
        default:
            break;
    }
}

constexpr uint32_t kMaxIndent = 100;

struct Pending {
    const Node* node;
    std::string_view role;
    uint32_t depth;
};

}  // namespace

std::string printAst(const Node& root, const AstPrintOptions& options) {
    std::string out;
    // Iterative, so that a very deep tree (a long left-nested sum, say) cannot overflow the stack.
    std::vector<Pending> stack{{&root, {}, 0}};
    std::vector<Pending> children;
    while (!stack.empty()) {
        Pending item = stack.back();
        stack.pop_back();
        const Node& node = *item.node;
        // Indentation grows with depth; past kMaxIndent levels the depth is written as a number instead, so a
        // very deep tree (a long chain of sums) prints in linear size.
        if (item.depth <= kMaxIndent) {
            out.append(size_t(item.depth) * 2, ' ');
        } else {
            out.append(size_t(kMaxIndent) * 2, ' ');
            out += "[" + std::to_string(item.depth) + "] ";
        }
        if (!item.role.empty()) {
            out += item.role;
            out += ": ";
        }
        out += nodeKindName(node.kind);
        describe(node, out);
        if (options.showLocations) out += " <" + std::to_string(node.line) + ":" + std::to_string(node.column) + ">";
        if (auto* expr = node.as<Expr>(); expr && expr->type)
            out += " : " + (options.typePrinter ? options.typePrinter(*expr->type) : std::string("<type>"));
        if (auto* decl = node.as<Decl>(); decl && decl->checked && options.declInfoPrinter)
            out += " => " + options.declInfoPrinter(*decl->checked);
        out += '\n';
        children.clear();
        forEachChildWithRole(node, [&](std::string_view role, const Node& child) {
            children.push_back({&child, role, item.depth + 1});
        });
        for (auto it = children.rbegin(); it != children.rend(); ++it) stack.push_back(*it);
    }
    return out;
}

}  // namespace facet::compiler::ast
