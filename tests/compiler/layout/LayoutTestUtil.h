#pragma once
// Checks a source text and lays out the types its `typealias` declarations name, so a test writes
// `typealias T0 = LightArray<PointLight, 4>;` and asks for T0's layout.
#include <gtest/gtest.h>

#include "SemaTestUtil.h"
#include "facet/compiler/layout/BlockBindingLayout.h"
#include "facet/compiler/layout/ProgramBindingLayout.h"

namespace facet::compiler::testing {

struct LayoutFixture {
    std::unique_ptr<Checked> checked;
    std::unique_ptr<layout::TypeLayoutBuilder> builder;

    /// The type the typealias `name` denotes (null when there is none).
    ast::Type* alias(std::string_view name) const {
        ast::Type* found = nullptr;
        ast::walkPreorder(*checked->module, [&](const ast::Node& n) {
            if (auto* a = n.as<ast::TypeAliasDecl>(); a && a->name.text() == name && a->checked)
                found = a->checked->type;
        });
        return found;
    }
    /// The global variable, struct or function declaration named `name`.
    template <class D>
    D* decl(std::string_view name) const {
        D* found = nullptr;
        ast::walkPreorder(*checked->module, [&](const ast::Node& n) {
            if (auto* d = n.as<D>(); d && d->name.text() == name) found = const_cast<D*>(d);
        });
        return found;
    }
    layout::TypeLayout layout(std::string_view aliasName, const layout::LayoutRules& rules) const {
        ast::Type* t = alias(aliasName);
        EXPECT_NE(t, nullptr) << aliasName;
        Result<layout::TypeLayout> r = builder->layoutOf(t, rules);
        EXPECT_TRUE(r.ok()) << r.message();
        return r.ok() ? r.value() : layout::TypeLayout{};
    }
    layout::BlockBindingLayout block(std::string_view aliasName, const layout::TextureSamplerUses& uses = {}) const {
        ast::Type* t = alias(aliasName);
        EXPECT_NE(t, nullptr) << aliasName;
        Result<layout::BlockBindingLayout> r = layout::layoutParameterBlock(t, *builder, uses);
        EXPECT_TRUE(r.ok()) << r.message();
        return r.ok() ? r.value() : layout::BlockBindingLayout{};
    }
};

inline LayoutFixture checkForLayout(const std::string& source) {
    LayoutFixture f;
    f.checked = checkSource(source);
    EXPECT_EQ(f.checked->diagnostics(), "");
    f.builder = std::make_unique<layout::TypeLayoutBuilder>(*f.checked->checker);
    return f;
}

/// The offset of field `path` ("a.b.c") in a layout tree, following struct fields only.
inline uint32_t offsetOf(const layout::TypeLayout& root, std::string_view path) {
    const layout::TypeLayout* node = &root;
    uint32_t offset = 0;
    while (!path.empty()) {
        size_t dot = path.find('.');
        std::string_view head = path.substr(0, dot);
        node = node->findField(head);
        if (node == nullptr) {
            ADD_FAILURE() << "no field " << head;
            return ~0u;
        }
        offset += node->offset;
        path = dot == std::string_view::npos ? std::string_view() : path.substr(dot + 1);
    }
    return offset;
}

/// Every number of a layout tree as text, for comparing two layouts.
inline std::string describe(const layout::TypeLayout& l) {
    std::string s = l.name + ":" + layout::layoutKindName(l.kind) + "@" + std::to_string(l.offset) + "/" +
                    std::to_string(l.size) + "/" + std::to_string(l.alignment) + " a" + std::to_string(l.arrayCount) +
                    "x" + std::to_string(l.arrayStride) + " m" + std::to_string(l.matrixStride) +
                    (l.matrixLayout == layout::MatrixLayout::RowMajor ? "r" : "c") + " r" +
                    std::to_string(int(l.resourceClass)) + (l.type ? " " + ast::typeName(l.type) : std::string());
    for (const auto& f : l.fields) s += " {" + describe(f) + "}";
    for (const auto& e : l.element) s += " [" + describe(e) + "]";
    return s;
}

inline std::string describe(const layout::BlockBindingLayout& b) {
    std::string s = b.name + " size " + std::to_string(b.uniformSize) + " data " + describe(b.data) + "\n";
    for (const auto& f : b.uniformFields)
        s += "  field " + f.path + " @" + std::to_string(f.offset) + " " + std::to_string(f.size) + "\n";
    for (const auto& sl : b.slots)
        s += "  slot " + sl.name + " " + layout::slotKindName(sl.kind) + " x" + std::to_string(sl.count) + " vk" +
             std::to_string(sl.vkBinding) + " gl" + std::to_string(sl.glIndex) + (sl.writable ? " rw" : "") +
             (sl.comparison ? " cmp" : "") + "\n";
    for (const auto& p : b.combinedPairs)
        s += "  pair " + std::to_string(p.textureSlot) + "." + std::to_string(p.textureElement) + " " +
             std::to_string(p.samplerSlot) + "." + std::to_string(p.samplerElement) + " unit " +
             std::to_string(p.glUnit) + "\n";
    for (size_t c = 0; c < layout::kGlBindingClassCount; ++c)
        s += " range" + std::to_string(c) + "=" + std::to_string(b.glRange[c]);
    for (const auto& child : b.children) s += "\n child " + child.pathInParent + ": " + describe(child);
    return s;
}

}  // namespace facet::compiler::testing
