#pragma once
// Several SV_ClipDistanceN / SV_CullDistanceN varyings share one gl_ClipDistance / gl_CullDistance array: as
// DXC packs them, in the order of their semantic index, each taking as many elements as it has components.
#include <map>
#include <string>

#include "facet/compiler/ir/Ir.h"

namespace facet::compiler::passes {

class DistanceVaryings {
public:
    /// Records the distance varyings of `type` (a leaf, or a struct whose fields carry semantics) written with
    /// `semantic` (the enclosing one, for fields without their own), as inputs or outputs.
    void collect(const ir::Module& module, const ir::Type* type, const std::string& semantic, bool input);
    /// The first array element of the varying `base` (SV_CLIPDISTANCE or SV_CULLDISTANCE) with `index`.
    uint32_t offset(const std::string& base, int index, bool input) const;
    /// The elements all of `base`'s varyings take together.
    uint32_t total(const std::string& base, bool input) const;
    /// True when two varyings of one direction have the same semantic and index.
    bool duplicated(const std::string& base, int index, bool input) const;

private:
    struct Use {
        uint32_t count = 0;
        uint32_t uses = 0;
    };
    std::map<std::pair<std::string, bool>, std::map<int, Use>> m_uses;  // (base, input) -> index -> use
};

/// The number of floats a distance varying of `type` holds: 1 for a float, N for a vector or an array of N
/// floats; 0 for any other type.
uint32_t distanceComponents(const ir::Type* type);

}  // namespace facet::compiler::passes
