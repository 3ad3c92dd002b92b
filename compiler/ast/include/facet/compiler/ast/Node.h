#pragma once
// The base of every AST node, its kind tag and the casts between node classes. Nodes are plain data owned by
// an AstContext (one arena per module); a pass reads and fills fields directly. Every node knows where it
// starts (span, and the line and column of that start, so an AST can be printed without its SourceManager).
#include <cstdint>
#include <string_view>

#include "facet/compiler/SourceManager.h"
#include "facet/compiler/ast/Arena.h"

namespace facet::compiler::ast {

/// The checker's types. The AST only holds pointers to them (null after parsing); the semantic checker
/// defines the class.
class Type;
/// The checker's per-declaration result (its resolved signature, type, conformances ...); null after parsing.
class DeclInfo;

enum class NodeKind : uint8_t {
#define FACET_AST_NODE(name) name,
#include "facet/compiler/ast/AstNodes.def"
};

/// "StructDecl", "BinaryExpr" ...
std::string_view nodeKindName(NodeKind kind);

/// A name as written: a view of the token's text and where it is; empty text means "no name". Kept to 16
/// bytes (the AST holds very many).
class Identifier {
public:
    Identifier() = default;
    Identifier(std::string_view text, SourceLoc loc) : m_data(text.data()), m_size(uint32_t(text.size())), loc(loc) {}
    std::string_view text() const { return {m_data, m_size}; }
    bool empty() const { return m_size == 0; }

private:
    const char* m_data = nullptr;
    uint32_t m_size = 0;

public:
    SourceLoc loc;
};

class Node {
public:
    /// From the node's first token to the end of its last one (length 0 when that is unknown).
    SourceSpan span;
    /// The line and column (1-based; the column saturates at 65535) of span.begin, resolved when the node was
    /// made, so that an AST prints without its SourceManager.
    uint32_t line = 0;
    uint16_t column = 0;
    NodeKind kind{};

    /// True when the node is a T (T is a concrete node class or one of the abstract families).
    template <typename T>
    bool is() const {
        return T::classof(kind);
    }
    /// This node as a T, or null when it is not one.
    template <typename T>
    T* as() {
        return is<T>() ? static_cast<T*>(this) : nullptr;
    }
    template <typename T>
    const T* as() const {
        return is<T>() ? static_cast<const T*>(this) : nullptr;
    }
};

/// The class for a node kind: every concrete class declares kKind and classof through this macro.
#define FACET_AST_CONCRETE(Name)                      \
    static constexpr NodeKind kKind = NodeKind::Name; \
    static bool classof(NodeKind k) { return k == NodeKind::Name; }

/// classof for an abstract family spanning [First, Last] in AstNodes.def order.
#define FACET_AST_FAMILY(First, Last) \
    static bool classof(NodeKind k) { return k >= NodeKind::First && k <= NodeKind::Last; }

}  // namespace facet::compiler::ast
