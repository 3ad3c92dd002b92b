#pragma once
// The owner of one module's AST: every node and child list is allocated from its arena and lives until the
// context is destroyed. Pointers into the AST stay valid while it lives; the token texts the AST's names
// view stay valid while the SourceManager lives, so the SourceManager must outlive the AST's users.
#include <type_traits>
#include <vector>

#include "facet/compiler/ast/Decl.h"

namespace facet::compiler::ast {

class AstContext {
public:
    AstContext() = default;
    AstContext(const AstContext&) = delete;
    AstContext& operator=(const AstContext&) = delete;

    /// A new node of class T with its kind set and every other field at its default.
    template <typename T>
    T* make() {
        static_assert(std::is_base_of_v<Node, T>, "make() creates AST nodes");
        static_assert(std::is_trivially_destructible_v<T>, "arena objects are never destroyed");
        T* node = new (m_arena.allocate(sizeof(T), alignof(T))) T();
        node->kind = T::kKind;
        ++m_nodeCount;
        return node;
    }

    /// An arena copy of `count` elements (a child list).
    template <typename T>
    ArenaSpan<T> copy(const T* data, size_t count) {
        static_assert(std::is_trivially_copyable_v<T> && std::is_trivially_destructible_v<T>);
        if (count == 0) return {};
        T* out = static_cast<T*>(m_arena.allocate(sizeof(T) * count, alignof(T)));
        std::memcpy(static_cast<void*>(out), data, sizeof(T) * count);
        return ArenaSpan<T>(out, uint32_t(count));
    }
    template <typename T>
    ArenaSpan<T> copy(const std::vector<T>& items) {
        return copy(items.data(), items.size());
    }

    Arena& arena() { return m_arena; }
    size_t nodeCount() const { return m_nodeCount; }

private:
    Arena m_arena;
    size_t m_nodeCount = 0;
};

}  // namespace facet::compiler::ast
