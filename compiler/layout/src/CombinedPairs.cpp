// GL has only combined samplers, so each (texture element, sampler element) pair the code uses becomes one
// texture unit. The pairs are sorted by texture slot and element (then sampler), not kept in the order the uses
// came in, so the units depend only on the block's type and the set of uses; a texture element that no use
// names still gets a unit, without a sampler, so every texture the block holds is reachable.
#include <algorithm>
#include <tuple>

#include "facet/compiler/layout/BlockBindingLayout.h"

namespace facet::compiler::layout::detail {

namespace {

std::string join(const std::string& path, const std::string& name) { return path.empty() ? name : path + "." + name; }

// The slot `path` names and how many of its elements one value of the owner holds.
Status findSlot(const BlockBindingLayout& block, const Occurrence& at, const std::string& path, SlotKind kind,
                uint32_t element, uint32_t& slotIndex, uint32_t& perInstance) {
    std::string name = join(at.path, path);
    const SlotLayout* slot = block.findSlot(name, &slotIndex);
    const char* what = kind == SlotKind::SampledTexture ? "texture" : "sampler";
    if (slot == nullptr || slot->kind != kind)
        return makeError("a texture-sampler use names '" + name + "', which is no " + what + " of the block");
    perInstance = slot->count / at.instances;
    if (element >= perInstance)
        return makeError("a texture-sampler use names element " + std::to_string(element) + " of '" + name +
                         "', which has " + std::to_string(perInstance));
    return Status::success();
}

// Whether a use recorded for `owner` applies to the block's type `at`. A use inside a generic struct's method is
// recorded for the struct's open self type (`StandardMaterialT<kFeatures>`); it applies to every instance, so
// an argument that is a generic parameter matches any argument, and the others must be equal.
bool ownerMatches(const ast::Type* at, const ast::Type* owner) {
    if (at == owner) return true;
    if (!at || !owner || at->kind != ast::TypeKind::Struct || owner->kind != ast::TypeKind::Struct) return false;
    if (at->decl != owner->decl || at->args.size() != owner->args.size()) return false;
    for (size_t i = 0; i < at->args.size(); ++i) {
        const ast::GenericArg& a = owner->args[i];
        const bool open = a.type ? a.type->kind == ast::TypeKind::GenericParam : a.value.isSymbolic();
        if (!open && !(a == at->args[i])) return false;
    }
    return true;
}

auto key(const CombinedPair& p) { return std::tie(p.textureSlot, p.textureElement, p.samplerSlot, p.samplerElement); }

}  // namespace

Result<std::vector<CombinedPair>> combinePairs(const BlockBindingLayout& block, const std::vector<Occurrence>& where,
                                               const TextureSamplerUses& uses) {
    std::vector<CombinedPair> pairs;
    for (const TextureSamplerUse& use : uses)
        for (const Occurrence& at : where) {
            if (!ownerMatches(at.type, use.owner)) continue;  // a use of another type (or of another block's)
            uint32_t texSlot = 0, texPer = 0, sampSlot = CombinedPair::kNoSampler, sampPer = 0;
            FACET_TRY(findSlot(block, at, use.texture, SlotKind::SampledTexture, use.textureElement, texSlot, texPer));
            if (!use.sampler.empty())
                FACET_TRY(findSlot(block, at, use.sampler, SlotKind::Sampler, use.samplerElement, sampSlot, sampPer));
            // The use holds for every value of the owner the path stands for (each element of an array of it).
            for (uint32_t i = 0; i < at.instances; ++i) {
                CombinedPair p;
                p.textureSlot = texSlot;
                p.textureElement = i * texPer + use.textureElement;
                p.samplerSlot = sampSlot;
                p.samplerElement = use.sampler.empty() ? 0 : i * sampPer + use.samplerElement;
                pairs.push_back(p);
            }
        }
    for (uint32_t s = 0; s < block.slots.size(); ++s) {
        if (block.slots[s].kind != SlotKind::SampledTexture) continue;
        for (uint32_t e = 0; e < block.slots[s].count; ++e) {
            bool used = std::any_of(pairs.begin(), pairs.end(),
                                    [&](const CombinedPair& p) { return p.textureSlot == s && p.textureElement == e; });
            if (!used) {
                CombinedPair p;
                p.textureSlot = s;
                p.textureElement = e;
                pairs.push_back(p);
            }
        }
    }
    std::sort(pairs.begin(), pairs.end(), [](const CombinedPair& a, const CombinedPair& b) { return key(a) < key(b); });
    pairs.erase(std::unique(pairs.begin(), pairs.end(),
                            [](const CombinedPair& a, const CombinedPair& b) { return key(a) == key(b); }),
                pairs.end());
    return pairs;
}

}  // namespace facet::compiler::layout::detail
