#pragma once
// A bump allocator for AST nodes and their child lists. Everything allocated from an Arena lives until the
// Arena is destroyed and is never destroyed individually, so only trivially destructible objects go in it
// (AstContext::make checks this). Identifiers and literal texts are not copied into it: they are views of
// token text, which the SourceManager keeps alive.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

namespace facet::compiler::ast {

class Arena {
public:
    /// `firstBlockSize` is the first block's size; later blocks double, up to 1 MiB.
    explicit Arena(size_t firstBlockSize = 16 * 1024) : m_nextBlockSize(firstBlockSize) {}
    ~Arena();
    Arena(const Arena&) = delete;
    Arena& operator=(const Arena&) = delete;

    /// Uninitialised memory of `size` bytes aligned to `align` (a power of two no larger than 16).
    void* allocate(size_t size, size_t align) {
        uintptr_t cur = (reinterpret_cast<uintptr_t>(m_cur) + (align - 1)) & ~uintptr_t(align - 1);
        if (m_cur == nullptr || cur + size > reinterpret_cast<uintptr_t>(m_end)) return allocateSlow(size, align);
        m_cur = reinterpret_cast<char*>(cur + size);
        m_used += size;
        return reinterpret_cast<void*>(cur);
    }
    /// Bytes handed out so far (for statistics and tests).
    size_t bytesUsed() const { return m_used; }

private:
    struct Block {
        char* data;
        size_t size;
        bool mapped;
    };
    void* allocateSlow(size_t size, size_t align);
    char* newBlock(size_t size);

    size_t m_nextBlockSize;
    char* m_cur = nullptr;
    char* m_end = nullptr;
    size_t m_used = 0;
    std::vector<Block> m_blocks;
};

/// A read-only view of an arena-allocated array: a child list of a node. Copyable, never owns.
template <typename T>
class ArenaSpan {
public:
    ArenaSpan() = default;
    ArenaSpan(T* data, uint32_t size) : m_data(data), m_size(size) {}

    T* begin() const { return m_data; }
    T* end() const { return m_data + m_size; }
    uint32_t size() const { return m_size; }
    bool empty() const { return m_size == 0; }
    T& operator[](uint32_t i) const { return m_data[i]; }
    T& front() const { return m_data[0]; }
    T& back() const { return m_data[m_size - 1]; }

private:
    T* m_data = nullptr;
    uint32_t m_size = 0;
};

}  // namespace facet::compiler::ast
