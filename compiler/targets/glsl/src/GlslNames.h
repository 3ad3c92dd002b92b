#pragma once
// GLSL identifiers for IR names: reserved words and `gl_` prefixes renamed, `__` collapsed (GLSL reserves
// it), and every name unique in its scope with a short numeric suffix (`LightArray_1`).
#include <set>
#include <string>

namespace facet::compiler::targets {

class NameTable {
public:
    NameTable();
    /// A legal, unused identifier close to `wanted`; it is taken from then on.
    std::string unique(const std::string& wanted);
    /// Marks `name` used (builtin names the emitter writes verbatim).
    void reserve(const std::string& name) { m_used.insert(name); }

private:
    std::set<std::string> m_used;
};

/// `wanted` as a legal GLSL identifier (not necessarily unique).
std::string legalIdentifier(const std::string& wanted);

}  // namespace facet::compiler::targets
