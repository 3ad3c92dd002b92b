#include "InputBinder.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <string_view>

#include "UniformPath.h"
#include "facet/compiler/sema/Type.h"

namespace facet::run {

namespace layout = compiler::layout;
using layout::LayoutKind;
using layout::TypeLayout;

/// A node of the reflected layout, and where its bytes and its resources live.
struct InputBinder::Place {
    uint32_t block = 0;
    const TypeLayout* node = nullptr;
    // The node's plain data is at `offset` in the block's uniform data, or, inside a ConstantBuffer, in the
    // contents of that uniform-buffer slot element.
    bool inUniformBuffer = false;
    uint32_t bufferSlot = 0;
    uint32_t bufferElement = 0;
    uint32_t offset = 0;
    // Resources are slots named by their field path from the block root without indices ("items.tex"); the
    // element is the flattened index over the arrays on the way, outermost first.
    std::string slotPath;
    uint32_t element = 0;
    std::string name;          // as the user would write it, for messages
    uint32_t component = ~0u;  // a vector's single component ("weights[0].x"): 4 bytes at offset
};

namespace {

std::string join(const std::string& path, const std::string& field) {
    return path.empty() ? field : path + "." + field;
}

uint32_t roundUp(uint32_t value, uint32_t alignment) {
    return alignment <= 1 ? value : (value + alignment - 1) / alignment * alignment;
}

/// How a node reads in messages: "'gParams.count' (int)".
std::string describe(const std::string& name, const TypeLayout& node) {
    std::string type = node.type ? compiler::ast::typeName(node.type) : layout::layoutKindName(node.kind);
    return "'" + name + "' (" + type + ")";
}

std::string withoutSpaces(std::string text) {
    text.erase(std::remove(text.begin(), text.end(), ' '), text.end());
    return text;
}

bool isCbufferNode(const TypeLayout& node) {
    // A `cbuffer` of loose parameters has no type of its own (ConstantBuffer<T> has T).
    return node.kind == LayoutKind::ConstantBuffer && node.type == nullptr && !node.element.empty();
}

/// The uniform buffer a ConstantBuffer's contents need: its std140 size, at least one 16-byte row.
uint32_t uniformBufferBytes(const TypeLayout& constantBuffer) {
    uint32_t size = constantBuffer.element.empty() ? 0 : constantBuffer.element[0].size;
    return std::max<uint32_t>(16, roundUp(size, 16));
}

/// Bytes of one scalar (or vector component) of the node: its scalar type's width, 4 when it has none.
uint32_t scalarBytes(const TypeLayout& node) {
    using compiler::ast::ScalarKind;
    if (!node.type) return 4;
    switch (node.type->scalar) {
        case ScalarKind::Int8:
        case ScalarKind::UInt8:
            return 1;
        case ScalarKind::Int16:
        case ScalarKind::UInt16:
        case ScalarKind::Half:
            return 2;
        case ScalarKind::Int64:
        case ScalarKind::UInt64:
        case ScalarKind::Double:
            return 8;
        default:
            return 4;
    }
}

bool isFloatingNode(const TypeLayout& node) {
    return node.type && compiler::ast::isFloatScalar(node.type->scalar);
}

Error at(const DirectiveLocation& location, const std::string& message) {
    return makeError(location.text() + ": error: " + message);
}

}  // namespace

InputBinder::InputBinder(const layout::ProgramBindingLayout& program) : m_program(program) {
    for (const layout::ProgramBlock& block : program.blocks) {
        BlockContents contents;
        contents.block = &block;
        contents.uniformData.assign(block.layout.uniformSize, 0);
        for (const layout::SlotLayout& slot : block.layout.slots) {
            std::vector<SlotContents> elements(slot.count);
            if (slot.kind == layout::SlotKind::UniformBuffer)
                for (SlotContents& e : elements) e.words.assign(uniformBufferBytes(slot.resource) / 4, 0);
            contents.slots.push_back(std::move(elements));
        }
        m_blocks.push_back(std::move(contents));
    }
}

Result<InputBinder::Place> InputBinder::blockRoot(uint32_t block) const {
    Place place;
    place.block = block;
    place.node = &m_program.blocks[block].layout.data;
    place.name = m_program.blocks[block].loose ? "" : m_program.blocks[block].parameterName;
    // A ParameterBlock's layout may be given as the block node itself: its fields are its element's.
    if (place.node->kind == LayoutKind::ParameterBlock && !place.node->element.empty())
        place.node = &place.node->element[0];
    return place;
}

/// Steps into what a ConstantBuffer or nested ParameterBlock node holds; other nodes stay as they are.
Result<InputBinder::Place> InputBinder::enterContainer(const Place& at) const {
    if (at.node->kind == LayoutKind::ConstantBuffer) {
        Result<uint32_t> slot = slotAt(at, layout::SlotKind::UniformBuffer);
        if (!slot.ok()) return slot.error();
        Place inside = at;
        inside.node = &at.node->element[0];
        inside.inUniformBuffer = true;
        inside.bufferSlot = slot.value();
        inside.bufferElement = at.element;
        inside.offset = 0;
        return inside;
    }
    if (at.node->kind == LayoutKind::ParameterBlock) {
        std::string childName = m_program.blocks[at.block].parameterName + "." + at.slotPath;
        for (uint32_t i = 0; i < m_program.blocks.size(); ++i) {
            if (m_program.blocks[i].parameterName != childName) continue;
            Result<Place> root = blockRoot(i);
            if (root.ok()) root.value().name = at.name;
            return root;
        }
        return makeError("the program has no block for the nested ParameterBlock " + describe(at.name, *at.node));
    }
    return at;
}

Result<InputBinder::Place> InputBinder::enterField(const Place& at, const std::string& field) const {
    Result<Place> container = enterContainer(at);
    if (!container.ok()) return container.error();
    const Place& from = container.value();
    if (from.node->kind == LayoutKind::Vector && from.component == ~0u && field.size() == 1) {
        // One component of a vector, named as the shader names it (x, y, z, w or r, g, b, a).
        size_t component = std::string_view("xyzw").find(field[0]);
        if (component == std::string_view::npos) component = std::string_view("rgba").find(field[0]);
        const uint32_t width = scalarBytes(*from.node);
        if (component != std::string_view::npos && component * width < from.node->size) {
            Place next = from;
            next.offset = from.offset + uint32_t(component) * width;
            next.component = uint32_t(component);
            next.name = join(from.name, field);
            return next;
        }
    }
    if (from.node->kind != LayoutKind::Struct)
        return makeError(describe(from.name, *from.node) + " has no field '" + field + "'");
    const TypeLayout* child = from.node->findField(field);
    if (!child) return makeError(describe(from.name, *from.node) + " has no field '" + field + "'");
    Place next = from;
    next.node = child;
    next.offset = from.offset + child->offset;
    next.slotPath = join(from.slotPath, field);
    next.name = join(from.name, field);
    return next;
}

Result<InputBinder::Place> InputBinder::enterIndex(const Place& at, uint32_t index) const {
    if (at.node->kind != LayoutKind::Array || at.node->element.empty())
        return makeError(describe(at.name, *at.node) + " is not an array: it has no element [" + std::to_string(index) +
                         "]");
    if (at.node->unsized || index >= at.node->arrayCount)
        return makeError("index " + std::to_string(index) + " is out of range of " + describe(at.name, *at.node) +
                         " (" + std::to_string(at.node->arrayCount) + " elements)");
    Place next = at;
    next.node = &at.node->element[0];
    next.offset = at.offset + index * at.node->arrayStride;
    next.element = at.element * at.node->arrayCount + index;
    next.name = at.name + "[" + std::to_string(index) + "]";
    return next;
}

Result<uint32_t> InputBinder::slotAt(const Place& at, layout::SlotKind kind) const {
    uint32_t index = 0;
    const layout::SlotLayout* slot = m_program.blocks[at.block].layout.findSlot(at.slotPath, &index);
    if (!slot)
        return makeError("block '" + m_program.blocks[at.block].parameterName + "' has no slot '" + at.slotPath +
                         "' for " + describe(at.name, *at.node));
    if (slot->kind != kind)
        return makeError(describe(at.name, *at.node) + " is a " + layout::slotKindName(slot->kind) + " slot, not a " +
                         layout::slotKindName(kind));
    if (at.element >= slot->count)
        return makeError("element " + std::to_string(at.element) + " is outside slot '" + slot->name + "'");
    return index;
}

Result<InputBinder::Place> InputBinder::resolve(const std::string& name) const {
    Result<std::vector<PathSegment>> parsed = parseFieldPath(name);
    if (!parsed.ok()) return parsed.error();
    const std::vector<PathSegment>& path = parsed.value();

    // Where the first segment is found decides the walk's start; the walk then takes the remaining segments.
    std::optional<Place> start;
    size_t next = 0;
    for (uint32_t b = 0; b < m_program.blocks.size() && !start; ++b) {
        const layout::ProgramBlock& block = m_program.blocks[b];
        if (!block.loose && block.parent < 0 && block.parameterName == path[0].field) {
            start = blockRoot(b).value();
            next = 1;
        }
    }
    for (uint32_t b = 0; b < m_program.blocks.size() && !start; ++b) {
        if (!m_program.blocks[b].loose) continue;
        Place root = blockRoot(b).value();
        if (root.node->findField(path[0].field)) {
            start = root;
            break;
        }
        for (const TypeLayout& field : root.node->fields) {  // a cbuffer's members are globals
            if (!isCbufferNode(field) || !field.element[0].findField(path[0].field)) continue;
            Result<Place> cbuffer = enterField(root, field.name);
            if (!cbuffer.ok()) return cbuffer.error();
            Result<Place> inside = enterContainer(cbuffer.value());
            if (!inside.ok()) return inside.error();
            start = inside.value();
            start->name.clear();
            break;
        }
    }
    if (!start)
        return makeError("unknown name '" + path[0].field + "': the program has no shader parameter of that name (" +
                         knownNames() + ")");
    Place place = *start;
    for (size_t i = next; i < path.size(); ++i) {
        Result<Place> step = path[i].isIndex() ? enterIndex(place, path[i].index) : enterField(place, path[i].field);
        if (!step.ok()) return step.error();
        place = step.value();
    }
    return place;
}

std::string InputBinder::knownNames() const {
    std::string names;
    auto add = [&](const std::string& name) { names += (names.empty() ? "" : ", ") + name; };
    for (const layout::ProgramBlock& block : m_program.blocks) {
        if (block.parent >= 0) continue;
        if (!block.loose) {
            add(block.parameterName);
            continue;
        }
        for (const TypeLayout& field : block.layout.data.fields) {
            add(field.name);
            if (isCbufferNode(field))
                for (const TypeLayout& member : field.element[0].fields) add(member.name);
        }
    }
    return names.empty() ? "it has none" : "it has: " + names;
}

Status InputBinder::apply(const InputDirective& directive) {
    Result<Place> place = resolve(directive.name);
    if (!place.ok()) return at(directive.location, place.error().message);
    Place target = place.value();
    if (target.name.empty()) target.name = directive.name;
    return write(target, directive.value);
}

Status InputBinder::write(const Place& place, const InputValue& value) {
    Status status;
    switch (value.kind) {
        case InputValue::Kind::StorageBuffer:
            status = writeBuffer(place, value);
            break;
        case InputValue::Kind::UniformBlock:
        case InputValue::Kind::UniformWords:
            status = writeUniformBlock(place, value);
            break;
        case InputValue::Kind::Object:
            status = writeObject(place, value);
            break;
        case InputValue::Kind::Array:
            status = writeArray(place, value);
            break;
        case InputValue::Kind::Texture:
            status = writeTexture(place, value);
            break;
        case InputValue::Kind::Sampler:
            status = writeSampler(place, value);
            break;
    }
    if (status.ok() || status.message().find(": error: ") != std::string::npos) return status;
    return at(value.location, status.message());
}

Status InputBinder::writeBuffer(const Place& place, const InputValue& value) {
    const TypeLayout& node = *place.node;
    // A ubuffer fills a storage buffer, or a typed buffer (Buffer<T>, RWBuffer<T>: its words are the texels).
    const bool texels = node.kind == LayoutKind::Resource && node.resourceClass == layout::ResourceClass::TexelBuffer;
    if (node.kind != LayoutKind::Resource || (node.resourceClass != layout::ResourceClass::StorageBuffer && !texels))
        return makeError(describe(place.name, node) + " is not a storage buffer: a ubuffer cannot fill it");
    Result<uint32_t> slot = slotAt(place, !texels        ? layout::SlotKind::StorageBuffer
                                          : node.writable ? layout::SlotKind::StorageTexelBuffer
                                                          : layout::SlotKind::UniformTexelBuffer);
    if (!slot.ok()) return slot.error();
    if (value.words.empty()) return makeError("the ubuffer for " + describe(place.name, node) + " has no data");
    SlotContents& contents = m_blocks[place.block].slots[slot.value()][place.element];
    if (contents.set) return makeError(describe(place.name, node) + " is given a buffer twice");
    contents.set = true;
    contents.output = value.output;
    // The data is raw words whatever the stride says (as in Slang's harness, where a structured buffer of a
    // larger element is filled from a stride-4 word list); the buffer is padded with zeros to whole elements.
    contents.words = value.words;
    contents.givenWords = value.words.size();
    if (!node.element.empty()) {
        const TypeLayout& element = node.element[0];
        const uint32_t strideWords = roundUp(element.size, element.alignment) / 4;
        if (strideWords > 0 && contents.words.size() % strideWords != 0)
            contents.words.resize((contents.words.size() / strideWords + 1) * strideWords, 0u);
    }
    contents.location = value.location.text();
    if (value.output) m_outputs.push_back({place.block, slot.value(), place.element, place.name, place.node});
    return {};
}

Status InputBinder::writeTexture(const Place& place, const InputValue& value) {
    const TypeLayout& node = *place.node;
    const TextureInput& texture = value.texture;
    const layout::SlotKind kind = texture.combined   ? layout::SlotKind::CombinedTextureSampler
                                  : texture.writable ? layout::SlotKind::StorageImage
                                                     : layout::SlotKind::SampledTexture;
    Result<uint32_t> slot = slotAt(place, kind);
    if (!slot.ok())
        return makeError(describe(place.name, node) + " is not a " +
                         (texture.combined ? "combined texture-sampler" : texture.writable ? "storage image" : "sampled texture") +
                         ": a " + texture.kindName +
                         " cannot fill it");
    const layout::SlotLayout& slotLayout = m_program.blocks[place.block].layout.slots[slot.value()];
    using layout::TextureShape;
    const bool arrayed = texture.arrayLength > 0;
    TextureShape wanted = texture.cube    ? (arrayed ? TextureShape::TextureCubeArray : TextureShape::TextureCube)
                          : texture.dimension == 1 ? TextureShape::Texture1D
                          : texture.dimension == 3 ? TextureShape::Texture3D
                          : arrayed                ? TextureShape::Texture2DArray
                                                   : TextureShape::Texture2D;
    if (slotLayout.textureShape != wanted)
        return makeError("shape mismatch: a " + texture.kindName + (arrayed ? " with arrayLength" : "") + " for " +
                         describe(place.name, node) + ", a " + layout::textureShapeName(slotLayout.textureShape) +
                         " slot");
    // The RHI's textures are 2D and cube maps (rhi/Types.h): anything else is named here, at the directive.
    if (texture.dimension != 2 || arrayed)
        return makeError(texture.kindName + (arrayed ? " with arrayLength" : "") +
                         ": the RHI makes 2D and cube textures only");
    SlotContents& contents = m_blocks[place.block].slots[slot.value()][place.element];
    if (contents.set) return makeError(describe(place.name, node) + " is given a texture twice");
    contents.set = true;
    contents.texture = true;
    contents.textureInput = texture;
    contents.location = value.location.text();
    return {};
}

Status InputBinder::writeSampler(const Place& place, const InputValue& value) {
    const TypeLayout& node = *place.node;
    Result<uint32_t> slot = slotAt(place, layout::SlotKind::Sampler);
    if (!slot.ok()) return makeError(describe(place.name, node) + " is not a sampler: a Sampler cannot fill it");
    const layout::SlotLayout& slotLayout = m_program.blocks[place.block].layout.slots[slot.value()];
    // Slang's tests give a SamplerComparisonState a plain `Sampler` as often as `Sampler(depthCompare)`: the
    // slot decides, so the sampler always compares where the shader compares (and never where it does not).
    if (value.depthCompare && !slotLayout.comparison)
        return makeError(describe(place.name, node) + " is a SamplerState: a Sampler(depthCompare) cannot fill it");
    SlotContents& contents = m_blocks[place.block].slots[slot.value()][place.element];
    if (contents.set) return makeError(describe(place.name, node) + " is given a sampler twice");
    contents.set = true;
    contents.sampler = true;
    contents.depthCompare = slotLayout.comparison;
    contents.pointFiltering = value.pointFiltering;
    contents.location = value.location.text();
    return {};
}

Status InputBinder::writeArray(const Place& place, const InputValue& value) {
    Result<Place> inside = enterContainer(place);
    if (!inside.ok()) return inside.error();
    const Place& target = inside.value();
    const TypeLayout& node = *target.node;
    if (node.kind != LayoutKind::Array || node.unsized)
        return makeError(describe(place.name, node) + " is not a sized array: a [...] value cannot fill it");
    // Slang's harness fills the elements given; the others keep zero (a resource element left out is reported
    // by checkComplete).
    if (value.fields.size() > node.arrayCount)
        return makeError("size mismatch: " + std::to_string(value.fields.size()) + " elements for " +
                         describe(place.name, node) + ", which has " + std::to_string(node.arrayCount));
    for (size_t i = 0; i < value.fields.size(); ++i) {
        Result<Place> element = enterIndex(target, uint32_t(i));
        if (!element.ok()) return at(value.fields[i].location, element.error().message);
        FACET_TRY(write(element.value(), value.fields[i]));
    }
    return {};
}

Status InputBinder::writeUniformBlock(const Place& place, const InputValue& value) {
    Result<Place> inside = enterContainer(place);
    if (!inside.ok()) return inside.error();
    const TypeLayout& node = *inside.value().node;
    if (!node.hasData || node.size == 0) {
        const char* what = value.kind == InputValue::Kind::UniformBlock ? "a cbuffer(...)" : "uniform data";
        return makeError(describe(place.name, *place.node) + " holds no plain data for " + std::string(what));
    }
    const bool scalarPlace = node.kind == LayoutKind::Scalar || inside.value().component != ~0u;
    if (!value.literal.empty() && scalarPlace)
        return writeLiteral(inside.value(), value, scalarBytes(node), isFloatingNode(node));
    // Raw words for a whole uniform buffer may run into its final padding (the buffer is rounded to 16 bytes).
    uint32_t room = place.node->kind == LayoutKind::ConstantBuffer ? uniformBufferBytes(*place.node)
                    : inside.value().component != ~0u              ? scalarBytes(node)
                                                                   : node.size;
    return writeData(inside.value(), value.words, room);
}

Status InputBinder::writeObject(const Place& place, const InputValue& value) {
    Result<Place> inside = enterContainer(place);
    if (!inside.ok()) return inside.error();
    const Place& target = inside.value();
    const TypeLayout& node = *target.node;
    if (!value.typeName.empty() && node.type &&
        withoutSpaces(value.typeName) != withoutSpaces(compiler::ast::typeName(node.type)))
        return makeError("type mismatch: 'new " + value.typeName + "' for " + describe(place.name, node));
    const uint32_t componentBytes = scalarBytes(node);
    size_t expected = node.kind == LayoutKind::Struct   ? node.fields.size()
                      : node.kind == LayoutKind::Array  ? node.arrayCount
                      : node.kind == LayoutKind::Vector ? node.size / componentBytes
                                                        : 0;
    if (node.kind != LayoutKind::Struct && node.kind != LayoutKind::Array && node.kind != LayoutKind::Vector)
        return makeError(describe(place.name, node) + " cannot take a {...} value (give its words with uniform(...))");
    const bool named = std::any_of(value.fields.begin(), value.fields.end(),
                                   [](const InputValue& field) { return !field.fieldName.empty(); });
    // Fields in order must all be given (a missing one is a mistake facet-run names); fields by name may be
    // any subset, as in Slang's harness, the others keeping zero.
    if (!named && value.fields.size() != expected)
        return makeError("size mismatch: " + std::to_string(value.fields.size()) + " values for " +
                         describe(place.name, node) + ", which has " + std::to_string(expected) +
                         (node.kind == LayoutKind::Struct ? " fields" : " elements"));
    if (named && node.kind != LayoutKind::Struct)
        return makeError(describe(place.name, node) + " has no fields: 'name: value' fills struct fields only");
    size_t nextInOrder = 0;
    for (size_t i = 0; i < value.fields.size(); ++i) {
        const InputValue& field = value.fields[i];
        if (node.kind == LayoutKind::Vector) {  // a vector's components: one number each, at the scalar's width
            if (field.kind != InputValue::Kind::UniformWords || field.words.size() != 1)
                return at(field.location, "a vector's components are single numbers");
            Place component = target;
            component.offset += uint32_t(i) * componentBytes;
            component.name += "[" + std::to_string(i) + "]";
            FACET_TRY(field.literal.empty() ? writeData(component, field.words, componentBytes)
                                            : writeLiteral(component, field, componentBytes, isFloatingNode(node)));
            continue;
        }
        Result<Place> part = makeError("");
        if (node.kind == LayoutKind::Array) {
            part = enterIndex(target, uint32_t(i));
        } else {
            size_t index = nextInOrder;
            if (!field.fieldName.empty()) {
                index = node.fields.size();
                for (size_t f = 0; f < node.fields.size(); ++f)
                    if (node.fields[f].name == field.fieldName) index = f;
                if (index == node.fields.size())
                    return at(field.location, describe(target.name, node) + " has no field '" + field.fieldName + "'");
            }
            if (index >= node.fields.size())
                return at(field.location, "size mismatch: more values than " + describe(target.name, node) +
                                              " has fields (" + std::to_string(node.fields.size()) + ")");
            nextInOrder = index + 1;
            part = enterField(target, node.fields[index].name);
        }
        if (!part.ok()) return at(field.location, part.error().message);
        FACET_TRY(write(part.value(), field));
    }
    return {};
}

Status InputBinder::writeLiteral(const Place& place, const InputValue& value, uint32_t bytes, bool floating) {
    const std::string& text = value.literal;
    const bool hex = text.find("0x") != std::string::npos || text.find("0X") != std::string::npos;
    const bool floatText = !hex && text.find_first_of(".eE") != std::string::npos;
    uint8_t data[8] = {};
    if (bytes != 8) {  // a literal kept for a 64-bit field (TestValues.cpp) must fit in 32 bits here
        Result<uint32_t> word = parseDataWord(text);
        if (!word.ok()) return makeError(word.error().message + " (" + describe(place.name, *place.node) + ")");
    }
    if (bytes == 4) return writeData(place, value.words, 4);
    if (bytes == 8) {
        std::string digits = text;
        if (!digits.empty() && (digits.back() == 'f' || digits.back() == 'F')) digits.pop_back();
        if (floatText || (floating && !hex)) {
            double number = std::strtod(digits.c_str(), nullptr);  // the literal at double precision
            std::memcpy(data, &number, 8);
        } else {
            int64_t number = text[0] == '-' ? std::strtoll(digits.c_str(), nullptr, 0)
                                            : int64_t(std::strtoull(digits.c_str(), nullptr, 0));
            std::memcpy(data, &number, 8);
        }
        return writeBytes(place, data, 8, 8);
    }
    // 1- and 2-byte scalars take an integer literal that fits (half bits written as 0x3C00, as Slang's tests do).
    if (floatText)
        return makeError("'" + text + "' for " + describe(place.name, *place.node) + ": a " + std::to_string(bytes * 8) +
                         "-bit field takes its bits as an integer (a half 1.0 is 0x3C00)");
    const uint32_t word = value.words[0];
    const uint32_t bits = bytes * 8;
    const uint32_t high = word >> bits;
    const bool negative = (word >> (bits - 1)) == (0xFFFFFFFFu >> (bits - 1));  // sign-extended
    if (high != 0 && !negative)
        return makeError("'" + text + "' does not fit in " + describe(place.name, *place.node) + " (" +
                         std::to_string(bits) + " bits)");
    std::memcpy(data, &word, bytes);  // the low bytes (little-endian)
    return writeBytes(place, data, bytes, bytes);
}

Status InputBinder::writeData(const Place& place, const std::vector<uint32_t>& words, uint32_t room) {
    return writeBytes(place, words.data(), uint64_t(words.size()) * 4, room);
}

Status InputBinder::writeBytes(const Place& place, const void* source, uint64_t bytes, uint32_t room) {
    const TypeLayout& node = *place.node;
    if (bytes > room)
        return makeError("size mismatch: " + std::to_string(bytes / 4) + " words (" + std::to_string(bytes) +
                         " bytes) for " + describe(place.name, node) + " of " + std::to_string(room) + " bytes");
    uint8_t* target = nullptr;
    size_t targetSize = 0;
    if (place.inUniformBuffer) {
        SlotContents& contents = m_blocks[place.block].slots[place.bufferSlot][place.bufferElement];
        contents.set = true;
        target = reinterpret_cast<uint8_t*>(contents.words.data());
        targetSize = contents.words.size() * 4;
    } else {
        std::vector<uint8_t>& data = m_blocks[place.block].uniformData;
        target = data.data();
        targetSize = data.size();
    }
    if (place.offset + bytes > targetSize)
        return makeError("internal: " + describe(place.name, node) + " at offset " + std::to_string(place.offset) +
                         " lies outside its uniform data (" + std::to_string(targetSize) + " bytes)");
    if (bytes) std::memcpy(target + place.offset, source, bytes);
    return {};
}

Status InputBinder::checkComplete() const {
    for (const BlockContents& contents : m_blocks) {
        const layout::BlockBindingLayout& block = contents.block->layout;
        for (size_t s = 0; s < block.slots.size(); ++s) {
            const layout::SlotLayout& slot = block.slots[s];
            std::string where = "'" + slot.name + "' (a " + layout::slotKindName(slot.kind) + " slot of block '" +
                                contents.block->parameterName + "')";
            for (size_t e = 0; e < contents.slots[s].size(); ++e)
                if (!contents.slots[s][e].set)
                    return makeError("shader parameter " + where +
                                     (slot.count > 1 ? " element " + std::to_string(e) : std::string()) +
                                     " has no //TEST_INPUT");
        }
    }
    return {};
}

}  // namespace facet::run
