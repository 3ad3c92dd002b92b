// Navigation and checked writes of BlockCursor. Navigation only moves pointers and adds offsets; strings are
// built when something fails (the message names the whole path) or when path() is asked for.
#include "facet/rhi/reflect/BlockCursor.h"

#include <cstring>

#include "facet/compiler/sema/Type.h"

namespace facet::rhi::reflect {

namespace layout = compiler::layout;
namespace ast = compiler::ast;
using layout::LayoutKind;

namespace {

/// The scalar kind a numeric node stores (an enum is its 32-bit int), or nullopt-like false for others.
bool storedScalar(const layout::TypeLayout& node, ast::ScalarKind& kind) {
    if (node.type == nullptr) return false;
    if (node.type->kind == ast::TypeKind::Enum) {
        kind = ast::ScalarKind::Int;
        return true;
    }
    if (!node.type->isNumericShape()) return false;
    kind = node.type->scalar;
    return true;
}

/// The numeric leaf under any arrays, or null when the node is not numeric (a struct, a resource...).
const layout::TypeLayout* numericLeaf(const layout::TypeLayout& node) {
    const layout::TypeLayout* n = &node;
    while (n->kind == LayoutKind::Array && !n->element.empty()) n = &n->element[0];
    const bool numeric = n->kind == LayoutKind::Scalar || n->kind == LayoutKind::Vector || n->kind == LayoutKind::Matrix;
    return numeric ? n : nullptr;
}

/// Components of a numeric node, arrays included (elements times each element's components).
size_t componentCount(const layout::TypeLayout& node) {
    switch (node.kind) {
        case LayoutKind::Scalar:
            return 1;
        case LayoutKind::Vector:
            return node.type->cols;
        case LayoutKind::Matrix:
            return size_t(node.type->rows) * node.type->cols;
        case LayoutKind::Array:
            return node.element.empty() ? 0 : node.arrayCount * componentCount(node.element[0]);
        default:
            return 0;
    }
}

std::string nodeTypeName(const layout::TypeLayout& node) {
    return node.type ? ast::typeName(node.type) : std::string(layout::layoutKindName(node.kind));
}

/// Writes `values` (4-byte components, matrices row-major) into the node at `offset`, component by component as
/// the layout stores them. `values` advances past what was written.
Status writeNode(ParameterBlock& block, const layout::TypeLayout& node, uint32_t offset, const uint8_t*& values) {
    switch (node.kind) {
        case LayoutKind::Scalar:
        case LayoutKind::Vector: {
            const size_t bytes = componentCount(node) * 4;
            FACET_TRY(block.setUniformBytes(offset, values, bytes));
            values += bytes;
            return {};
        }
        case LayoutKind::Matrix: {
            const uint32_t rows = node.type->rows, cols = node.type->cols;
            const bool rowMajor = node.matrixLayout == layout::MatrixLayout::RowMajor;
            const uint32_t vectors = rowMajor ? rows : cols, size = rowMajor ? cols : rows;
            for (uint32_t v = 0; v < vectors; ++v) {
                uint8_t stored[16];
                for (uint32_t i = 0; i < size; ++i) {
                    const uint32_t r = rowMajor ? v : i, c = rowMajor ? i : v;
                    std::memcpy(stored + 4 * i, values + 4 * (r * cols + c), 4);
                }
                FACET_TRY(block.setUniformBytes(offset + v * node.matrixStride, stored, 4 * size));
            }
            values += 4 * size_t(rows) * cols;
            return {};
        }
        case LayoutKind::Array:
            for (uint32_t i = 0; i < node.arrayCount; ++i)
                FACET_TRY(writeNode(block, node.element[0], offset + i * node.arrayStride, values));
            return {};
        default:
            return makeError("not plain data");
    }
}

const char* scalarNoun(ast::ScalarKind kind, bool plural) {
    switch (kind) {
        case ast::ScalarKind::Float:
            return plural ? "floats" : "float";
        case ast::ScalarKind::Int:
            return plural ? "ints" : "int";
        case ast::ScalarKind::UInt:
            return plural ? "uints" : "uint";
        case ast::ScalarKind::Bool:
            return plural ? "bools" : "bool";
        default:
            return ast::scalarName(kind);
    }
}

}  // namespace

BlockCursor::BlockCursor(ParameterBlock& block, const layout::BlockBindingLayout& layout)
    : m_block(&block), m_layout(&layout), m_node(&layout.data) {}

BlockCursor BlockCursor::withError(std::string message, std::string_view step) const {
    BlockCursor c = *this;
    c.m_error = std::make_shared<const std::string>(path() + std::string(step) + ": " + message);
    c.m_node = nullptr;
    return c;
}

BlockCursor BlockCursor::operator[](std::string_view name) const {
    if (!valid()) return *this;
    const layout::TypeLayout& node = *m_node;
    if (node.kind == LayoutKind::ParameterBlock)
        return withError("is a nested " + nodeTypeName(node) +
                         ": fill it through a cursor on its own block (the layout's children), not field '" +
                         std::string(name) + "'");
    if (node.kind == LayoutKind::ConstantBuffer)
        return withError("is a " + nodeTypeName(node) + ", a buffer of its own (bind one with setUniformBuffer): "
                         "its field '" + std::string(name) + "' is not in this block");
    if (node.kind != LayoutKind::Struct)
        return withError("is a " + nodeTypeName(node) + " (" + layout::layoutKindName(node.kind) +
                         "), not a struct: it has no field '" + std::string(name) + "'" +
                         (node.kind == LayoutKind::Array ? " (index the array first)" : ""));
    const layout::TypeLayout* field = nullptr;
    for (const layout::TypeLayout& f : node.fields)
        if (f.name == name) {
            field = &f;
            break;
        }
    if (field == nullptr) {
        std::string known;
        for (const layout::TypeLayout& f : node.fields) known += (known.empty() ? "" : ", ") + f.name;
        return withError("no field '" + std::string(name) + "' in " + nodeTypeName(node) + " (its fields: " +
                         (known.empty() ? "none" : known) + ")");
    }
    if (m_depth == kMaxDepth) return withError("the path is longer than " + std::to_string(kMaxDepth) + " steps");
    BlockCursor c = *this;
    c.m_steps[c.m_depth++] = Step{field, 0};
    c.m_node = field;
    c.m_offset = m_offset + field->offset;
    return c;
}

BlockCursor BlockCursor::operator[](uint32_t index) const { return (*this)[size_t(index)]; }

BlockCursor BlockCursor::operator[](int index) const {
    if (index < 0) {
        if (!valid()) return *this;
        return withError("index " + std::to_string(index) + " is negative", "[" + std::to_string(index) + "]");
    }
    return (*this)[size_t(index)];
}

BlockCursor BlockCursor::operator[](size_t index) const {
    if (!valid()) return *this;
    const layout::TypeLayout& node = *m_node;
    if (node.kind != LayoutKind::Array || node.element.empty())
        return withError("is a " + nodeTypeName(node) + " (" + layout::layoutKindName(node.kind) +
                         "), not an array: it has no element " + std::to_string(index));
    if (node.unsized) return withError("is an unsized array, which a block cannot hold");
    if (index >= node.arrayCount)
        return withError("index " + std::to_string(index) + " out of range (array of " +
                             std::to_string(node.arrayCount) + ")",
                         "[" + std::to_string(index) + "]");
    if (m_depth == kMaxDepth) return withError("the path is longer than " + std::to_string(kMaxDepth) + " steps");
    BlockCursor c = *this;
    c.m_steps[c.m_depth++] = Step{nullptr, uint32_t(index)};
    c.m_node = &node.element[0];
    c.m_offset = m_offset + uint32_t(index) * node.arrayStride;
    c.m_element = m_element * node.arrayCount + uint32_t(index);
    return c;
}

BlockCursor BlockCursor::on(ParameterBlock& block) const {
    BlockCursor c = *this;
    c.m_block = &block;
    if (m_layout && (block.layout()->uniformSize() != m_layout->uniformSize ||
                     block.layout()->slotCount() != m_layout->slots.size()))
        return c.withError("block '" + block.layout()->name() + "' was not made from this layout");
    return c;
}

Status BlockCursor::status() const {
    if (m_error) return makeError(*m_error);
    if (m_node == nullptr) return makeError("the cursor is not bound to a block");
    return {};
}

std::string BlockCursor::path() const {
    std::string s = m_layout ? m_layout->name : std::string("<unbound cursor>");
    for (uint32_t i = 0; i < m_depth; ++i) {
        if (m_steps[i].field) {
            s += "." + m_steps[i].field->name;
        } else {
            s += "[" + std::to_string(m_steps[i].index) + "]";
        }
    }
    return s;
}

Status BlockCursor::fail(std::string_view what) const { return makeError(path() + ": " + std::string(what)); }

Status BlockCursor::typeError(std::string_view expected, std::string_view given) const {
    return fail("expected " + std::string(expected) + ", given " + std::string(given));
}

/// What the node takes, for type errors: "float4 (4 floats)", "int", "PointLight (a struct: ...)".
std::string BlockCursor::expectedName() const {
    const layout::TypeLayout& node = *m_node;
    std::string name = nodeTypeName(node);
    if (const layout::TypeLayout* leaf = numericLeaf(node)) {
        ast::ScalarKind kind;
        const size_t n = componentCount(node);
        if (n > 1 && storedScalar(*leaf, kind))
            return name + " (" + std::to_string(n) + " " + scalarNoun(kind, true) + ")";
        return name;
    }
    switch (node.kind) {
        case LayoutKind::Struct:
            return name + " (a struct: write its fields, or setBytes with its " + std::to_string(node.size) +
                   " bytes)";
        case LayoutKind::Array:
            return name + " (an array of structs: index it, or setBytes with its " + std::to_string(node.size) +
                   " bytes)";
        case LayoutKind::Resource:
            return name + " (a resource)";
        default:
            return name;
    }
}

Status BlockCursor::writeComponents(const void* values, size_t count, int scalarKind, const char* given) const {
    FACET_TRY(status());
    const ast::ScalarKind want = ast::ScalarKind(scalarKind);
    const layout::TypeLayout* leaf = numericLeaf(*m_node);
    ast::ScalarKind kind;
    if (leaf == nullptr || !storedScalar(*leaf, kind) || kind != want) return typeError(expectedName(), given);
    if (componentCount(*m_node) != count) return typeError(expectedName(), given);
    if (values == nullptr && count > 0) return fail(std::string("given a null pointer to ") + given);
    const uint8_t* bytes = static_cast<const uint8_t*>(values);
    Status s = writeNode(*m_block, *m_node, m_offset, bytes);
    if (!s.ok()) return fail(s.message());
    return {};
}

Status BlockCursor::set(float value) const {
    return writeComponents(&value, 1, int(ast::ScalarKind::Float), "float");
}

Status BlockCursor::set(int32_t value) const { return writeComponents(&value, 1, int(ast::ScalarKind::Int), "int"); }

Status BlockCursor::set(uint32_t value) const {
    return writeComponents(&value, 1, int(ast::ScalarKind::UInt), "uint");
}

Status BlockCursor::set(bool value) const {
    const uint32_t word = value ? 1u : 0u;  // std140 stores a bool as a 32-bit value
    return writeComponents(&word, 1, int(ast::ScalarKind::Bool), "bool");
}

Status BlockCursor::setFloats(const float* values, size_t count) const {
    const std::string given = std::to_string(count) + (count == 1 ? " float" : " floats");
    return writeComponents(values, count, int(ast::ScalarKind::Float), given.c_str());
}

Status BlockCursor::setInts(const int32_t* values, size_t count) const {
    const std::string given = std::to_string(count) + (count == 1 ? " int" : " ints");
    return writeComponents(values, count, int(ast::ScalarKind::Int), given.c_str());
}

Status BlockCursor::setUInts(const uint32_t* values, size_t count) const {
    const std::string given = std::to_string(count) + (count == 1 ? " uint" : " uints");
    return writeComponents(values, count, int(ast::ScalarKind::UInt), given.c_str());
}

Status BlockCursor::setBytes(const void* data, size_t size) const {
    FACET_TRY(status());
    const layout::TypeLayout& node = *m_node;
    const std::string given = std::to_string(size) + " bytes";
    if (!node.hasData || node.kind == LayoutKind::Resource || node.kind == LayoutKind::ConstantBuffer ||
        node.kind == LayoutKind::ParameterBlock)
        return typeError(nodeTypeName(node) + " (no plain data in this block)", given);
    if (size != node.size) return typeError(nodeTypeName(node) + " (" + std::to_string(node.size) + " bytes)", given);
    if (data == nullptr) return fail("given a null pointer to " + given);
    Status s = m_block->setUniformBytes(m_offset, data, size);
    if (!s.ok()) return fail(s.message());
    return {};
}

}  // namespace facet::rhi::reflect
