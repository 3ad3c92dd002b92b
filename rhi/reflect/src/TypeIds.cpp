// TypeIdRegistry: a pointer map and a vector; the name is spelt once, when a type first gets its ID.
#include "facet/rhi/reflect/TypeIds.h"

#include "facet/compiler/sema/Type.h"

namespace facet::rhi::reflect {

TypeId TypeIdRegistry::idOf(compiler::TypeRef type) {
    if (!type) return kInvalid;
    auto [it, inserted] = m_ids.try_emplace(type.type, TypeId(m_types.size()));
    if (inserted) m_types.push_back(Entry{type, compiler::ast::typeName(type.type)});
    return it->second;
}

TypeId TypeIdRegistry::find(compiler::TypeRef type) const {
    auto it = m_ids.find(type.type);
    return it == m_ids.end() ? kInvalid : it->second;
}

Result<compiler::TypeRef> TypeIdRegistry::typeOf(TypeId id) const {
    if (id >= m_types.size())
        return makeError("type id " + std::to_string(id) + " was not given out by this registry (it has " +
                         std::to_string(m_types.size()) + " types)");
    return m_types[id].type;
}

const std::string& TypeIdRegistry::nameOf(TypeId id) const {
    if (id < m_types.size()) return m_types[id].name;
    m_invalidName = "<invalid type id " + std::to_string(id) + ">";
    return m_invalidName;
}

}  // namespace facet::rhi::reflect
