#include "facet/compiler/ast/Arena.h"

#include <algorithm>
#include <new>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace facet::compiler::ast {

namespace {

char* alignUp(char* p, size_t align) {
    return reinterpret_cast<char*>((reinterpret_cast<uintptr_t>(p) + (align - 1)) & ~uintptr_t(align - 1));
}

// Blocks grow geometrically up to this size: few allocations for a large module, little waste for a small one.
constexpr size_t kMaxBlockSize = 1024 * 1024;

}  // namespace

char* Arena::newBlock(size_t size) {
#if defined(__linux__)
    // A large AST is written once, front to back; populating the pages in one call is much cheaper than
    // faulting them in one at a time (notably in virtual machines).
    if (size >= 256 * 1024) {
        void* p = mmap(nullptr, size, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_POPULATE, -1, 0);
        if (p != MAP_FAILED) {
            m_blocks.push_back({static_cast<char*>(p), size, true});
            return static_cast<char*>(p);
        }
    }
#endif
    char* p = new char[size];  // not value-initialised: the arena writes every byte it hands out
    m_blocks.push_back({p, size, false});
    return p;
}

Arena::~Arena() {
    for (const Block& block : m_blocks) {
#if defined(__linux__)
        if (block.mapped) {
            munmap(block.data, block.size);
            continue;
        }
#endif
        delete[] block.data;
    }
}

void* Arena::allocateSlow(size_t size, size_t align) {
    m_used += size;
    if (size + align > m_nextBlockSize / 4) {
        // A large request (a long child list) gets a block of its own; the current block keeps its space.
        return alignUp(newBlock(size + align), align);
    }
    size_t blockSize = m_nextBlockSize;
    m_nextBlockSize = std::min(m_nextBlockSize * 2, std::max(kMaxBlockSize, m_nextBlockSize));
    char* block = newBlock(blockSize);
    char* result = alignUp(block, align);
    m_cur = result + size;
    m_end = block + blockSize;
    return result;
}

}  // namespace facet::compiler::ast
