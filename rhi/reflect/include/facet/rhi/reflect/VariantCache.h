#pragma once
// A cache of pipeline variants keyed by tuples of type IDs (docs/block-cursor.md "The variant cache"): a
// renderer asks for the pipeline of (material type, light environment type) on every draw; find() answers from
// an open-addressing table with no allocation and no strings, and findOrCreate() compiles a missing variant once
// through a callback. A failed compile is returned and not stored, so the next call tries again. Values live in
// a std::deque, so pointers to them stay valid while the table grows. Not thread-safe.
#include <array>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <initializer_list>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "facet/common/Result.h"
#include "facet/rhi/reflect/TypeIds.h"

namespace facet::rhi::reflect {

/// A tuple of up to kMax type IDs. Building one with more IDs marks it invalid (find misses, findOrCreate fails)
/// instead of overrunning.
template <size_t kMax = 4>
class BasicVariantKey {
public:
    /// The empty key.
    BasicVariantKey() = default;
    /// A key of these IDs, in order.
    BasicVariantKey(std::initializer_list<TypeId> ids) {
        for (TypeId id : ids) push(id);
    }
    /// Appends an ID (past kMax the key becomes invalid).
    void push(TypeId id) {
        if (m_length < kMax) {
            m_ids[m_length++] = id;
        } else {
            m_overflow = true;
        }
    }
    /// Whether the key holds at most kMax IDs.
    bool valid() const { return !m_overflow; }
    /// How many IDs the key holds.
    uint32_t length() const { return m_length; }
    /// The i-th ID.
    TypeId operator[](size_t i) const { return m_ids[i]; }
    /// Equal length and IDs (unused entries are always zero, so the arrays compare whole).
    bool operator==(const BasicVariantKey& o) const {
        return m_length == o.m_length && m_overflow == o.m_overflow && m_ids == o.m_ids;
    }
    /// A well-mixed 64-bit hash of the IDs and the length (no strings).
    uint64_t hash() const {
        uint64_t h = 0x9e3779b97f4a7c15ull ^ m_length;
        for (uint32_t i = 0; i < m_length; ++i) {
            h ^= m_ids[i] + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
            h *= 0xff51afd7ed558ccdull;
            h ^= h >> 33;
        }
        return h;
    }
    /// "(3, 7)", for messages.
    std::string toString() const {
        std::string s = "(";
        for (uint32_t i = 0; i < m_length; ++i) s += (i ? ", " : "") + std::to_string(m_ids[i]);
        return s + (m_overflow ? ", ...)" : ")");
    }

private:
    std::array<TypeId, kMax> m_ids{};
    uint32_t m_length = 0;
    bool m_overflow = false;
};

/// The usual key: up to four type IDs.
using VariantKey = BasicVariantKey<4>;

template <class Value, size_t kMaxKey = 4>
class VariantCache {
public:
    /// The key type of this cache.
    using Key = BasicVariantKey<kMaxKey>;

    /// The value stored for `key`, or null. No allocation, no strings: the per-draw lookup.
    const Value* find(const Key& key) const {
        const uint32_t entry = lookup(key, key.hash());
        if (entry == kEmpty) {
            ++m_misses;
            return nullptr;
        }
        ++m_hits;
        return &m_entries[entry].value;
    }

    /// The value for `key`, made by `factory` the first time. `factory` is called as factory(key) or factory()
    /// and returns Result<Value>; its error is returned (prefixed with the key) and nothing is stored.
    template <class Factory>
    Result<const Value*> findOrCreate(const Key& key, Factory&& factory) {
        if (!key.valid())
            return makeError("variant cache: key " + key.toString() + " has more than " + std::to_string(kMaxKey) +
                             " type IDs");
        const uint64_t hash = key.hash();
        uint32_t entry = lookup(key, hash);
        if (entry != kEmpty) {
            ++m_hits;
            return &m_entries[entry].value;
        }
        ++m_misses;
        Result<Value> made = callFactory(key, std::forward<Factory>(factory));
        if (!made.ok()) {
            ++m_failures;
            return makeError("variant " + key.toString() + ": " + made.error().message);
        }
        // The factory may itself have used the cache (and grown it): look again before inserting.
        entry = lookup(key, hash);
        if (entry != kEmpty) return &m_entries[entry].value;
        return &insert(key, hash, std::move(made.value()));
    }

    /// How many variants are stored.
    size_t size() const { return m_entries.size(); }
    /// Lookups that found their key (find and findOrCreate).
    uint64_t hits() const { return m_hits; }
    /// Lookups that did not (each findOrCreate miss calls the factory once).
    uint64_t misses() const { return m_misses; }
    /// Factory calls that failed.
    uint64_t failures() const { return m_failures; }
    /// Visits every stored (key, value), in insertion order.
    template <class Visitor>
    void forEach(Visitor&& visit) const {
        for (const Entry& e : m_entries) visit(e.key, e.value);
    }
    /// Drops every variant (pointers handed out become invalid) and the counters.
    void clear() {
        m_entries.clear();
        m_table.clear();
        m_hits = m_misses = m_failures = 0;
    }

private:
    static constexpr uint32_t kEmpty = ~0u;
    struct Entry {
        Key key;
        Value value;
    };
    /// One table cell: the entry index and some hash bits, to skip most key compares.
    struct Cell {
        uint32_t entry = kEmpty;
        uint32_t hashBits = 0;
    };

    template <class Factory>
    static Result<Value> callFactory(const Key& key, Factory&& factory) {
        if constexpr (std::is_invocable_v<Factory, const Key&>) {
            return std::forward<Factory>(factory)(key);
        } else {
            return std::forward<Factory>(factory)();
        }
    }

    uint32_t lookup(const Key& key, uint64_t hash) const {
        if (m_table.empty() || !key.valid()) return kEmpty;
        const size_t mask = m_table.size() - 1;
        const uint32_t bits = uint32_t(hash >> 32);
        for (size_t i = size_t(hash) & mask;; i = (i + 1) & mask) {  // linear probing; the table is never full
            const Cell& cell = m_table[i];
            if (cell.entry == kEmpty) return kEmpty;
            if (cell.hashBits == bits && m_entries[cell.entry].key == key) return cell.entry;
        }
    }

    Value& insert(const Key& key, uint64_t hash, Value&& value) {
        if ((m_entries.size() + 1) * 2 > m_table.size()) grow();  // load factor at most one half
        m_entries.push_back(Entry{key, std::move(value)});
        place(uint32_t(m_entries.size() - 1), hash);
        return m_entries.back().value;
    }

    void place(uint32_t entry, uint64_t hash) {
        const size_t mask = m_table.size() - 1;
        size_t i = size_t(hash) & mask;
        while (m_table[i].entry != kEmpty) i = (i + 1) & mask;
        m_table[i] = Cell{entry, uint32_t(hash >> 32)};
    }

    void grow() {
        m_table.assign(m_table.empty() ? 16 : m_table.size() * 2, Cell{});
        for (uint32_t e = 0; e < m_entries.size(); ++e) place(e, m_entries[e].key.hash());
    }

    std::deque<Entry> m_entries;
    std::vector<Cell> m_table;  // a power of two long, or empty
    mutable uint64_t m_hits = 0;
    mutable uint64_t m_misses = 0;
    uint64_t m_failures = 0;
};

}  // namespace facet::rhi::reflect
