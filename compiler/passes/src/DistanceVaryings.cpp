#include "DistanceVaryings.h"

#include <cctype>

#include "facet/compiler/passes/IrUtil.h"

namespace facet::compiler::passes {

namespace {

using ast::TypeKind;

/// SV_ClipDistance1 -> ("SV_CLIPDISTANCE", 1); no digits: index 0.
std::pair<std::string, int> baseAndIndex(const std::string& semantic) {
    std::string name = semantic;
    for (char& c : name) c = char(std::toupper(static_cast<unsigned char>(c)));
    size_t digits = name.size();
    while (digits > 0 && std::isdigit(static_cast<unsigned char>(name[digits - 1]))) --digits;
    if (digits == name.size()) return {name, 0};
    return {name.substr(0, digits), std::stoi(name.substr(digits))};
}

}  // namespace

uint32_t distanceComponents(const ir::Type* type) {
    if (type->kind == TypeKind::Scalar) return type->scalar == ast::ScalarKind::Float ? 1 : 0;
    if (type->kind == TypeKind::Vector) return type->scalar == ast::ScalarKind::Float ? type->cols : 0;
    if (type->kind == TypeKind::Array && type->count.isConst() && type->element->kind == TypeKind::Scalar &&
        type->element->scalar == ast::ScalarKind::Float)
        return uint32_t(type->count.value);
    return 0;
}

void DistanceVaryings::collect(const ir::Module& module, const ir::Type* type, const std::string& semantic, bool input) {
    if (type->kind == TypeKind::Struct) {
        if (const ir::StructDef* def = structOf(module, type))
            for (const ir::Field& f : def->fields) collect(module, f.type, f.semantic.empty() ? semantic : f.semantic.name, input);
        return;
    }
    auto [base, index] = baseAndIndex(semantic);
    if (base != "SV_CLIPDISTANCE" && base != "SV_CULLDISTANCE") return;
    Use& use = m_uses[{base, input}][index];
    use.count = distanceComponents(type);
    ++use.uses;
}

uint32_t DistanceVaryings::offset(const std::string& base, int index, bool input) const {
    auto it = m_uses.find({base, input});
    if (it == m_uses.end()) return 0;
    uint32_t at = 0;
    for (const auto& [i, use] : it->second) {
        if (i >= std::max(index, 0)) break;
        at += use.count;
    }
    return at;
}

uint32_t DistanceVaryings::total(const std::string& base, bool input) const {
    auto it = m_uses.find({base, input});
    if (it == m_uses.end()) return 0;
    uint32_t n = 0;
    for (const auto& [i, use] : it->second) n += use.count;
    return n;
}

bool DistanceVaryings::duplicated(const std::string& base, int index, bool input) const {
    auto it = m_uses.find({base, input});
    if (it == m_uses.end()) return false;
    auto use = it->second.find(std::max(index, 0));
    return use != it->second.end() && use->second.uses > 1;
}

}  // namespace facet::compiler::passes
