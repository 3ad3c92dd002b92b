#pragma once
// Small dense integer IDs for concrete types (docs/block-cursor.md "Type IDs"): a renderer names each material
// and light-environment type once at load, and from then on keys its pipeline variants by tuples of these IDs
// (VariantCache.h) instead of by type names. The checker interns types, so a type's pointer is its identity;
// the registry hands out 0, 1, 2, ... in the order types are first seen. Not for the per-draw path (it hashes
// a pointer); look IDs up at load and keep them.
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "facet/common/Result.h"
#include "facet/compiler/Session.h"

namespace facet::rhi::reflect {

/// A type's ID in one TypeIdRegistry.
using TypeId = uint32_t;

class TypeIdRegistry {
public:
    /// No type has this ID.
    static constexpr TypeId kInvalid = ~0u;

    /// The ID of `type`, assigned on first sight (the next dense ID); kInvalid for a null type.
    TypeId idOf(compiler::TypeRef type);
    /// The ID of an already registered type, or kInvalid (assigns nothing).
    TypeId find(compiler::TypeRef type) const;
    /// The type with this ID; an error for an ID this registry did not give out.
    Result<compiler::TypeRef> typeOf(TypeId id) const;
    /// The type's name as diagnostics spell it ("LightArray<PointLight,4>"); "<invalid type id N>" otherwise.
    const std::string& nameOf(TypeId id) const;
    /// How many types have IDs (the IDs are 0 .. size() - 1).
    uint32_t size() const { return uint32_t(m_types.size()); }

private:
    struct Entry {
        compiler::TypeRef type;
        std::string name;
    };
    std::unordered_map<const compiler::ast::Type*, TypeId> m_ids;
    std::vector<Entry> m_types;
    mutable std::string m_invalidName;  // what nameOf returns for an unknown ID
};

}  // namespace facet::rhi::reflect
