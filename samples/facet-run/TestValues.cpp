#include "TestValues.h"

#include <cerrno>
#include <charconv>
#include <cstdlib>
#include <optional>

namespace facet::run {

namespace {

Error errorAt(const DirectiveLocation& at, const std::string& message) {
    return makeError(at.text() + ": error: " + message);
}

Status parseDataList(DirectiveReader& in, std::vector<uint32_t>& words) {
    FACET_TRY(in.expect('[', "to start the data list"));
    while (!in.accept(']')) {
        if (in.atEnd()) return in.errorHere("the data list has no closing ']'");
        in.accept(',');  // Slang's tests separate words with spaces; commas are tolerated
        if (in.peek() == ']') continue;
        DirectiveLocation at = in.here();
        std::string_view token = in.token();
        if (token.empty()) return in.errorHere("expected a data word" + in.found());
        Result<uint32_t> word = parseDataWord(token);
        if (!word.ok()) return errorAt(at, word.error().message);
        words.push_back(word.value());
    }
    return {};
}

Result<uint32_t> parseCount(DirectiveReader& in, std::string_view option) {
    DirectiveLocation at = in.here();
    std::string_view token = in.token();
    uint32_t value = 0;
    auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (token.empty() || error != std::errc() || end != token.data() + token.size())
        return errorAt(at, "option '" + std::string(option) + "' needs a whole number, found '" + std::string(token) + "'");
    return value;
}

enum class KindClass { Buffer, Data, Texture, Sampler };

struct KindInfo {
    const char* name;
    KindClass kindClass;
    uint32_t dimension;
    bool cube;
    bool writable;
    bool combined = false;  // TextureSampler*: a combined texture-sampler (Sampler2D)
};

// The kinds of Slang's harness that facet-run makes (parseVal in shader-input-layout.cpp).
constexpr KindInfo kKinds[] = {
    {"ubuffer", KindClass::Buffer, 0, false, false},       {"cbuffer", KindClass::Data, 0, false, false},
    {"uniform", KindClass::Data, 0, false, false},         {"Texture1D", KindClass::Texture, 1, false, false},
    {"Texture2D", KindClass::Texture, 2, false, false},    {"Texture3D", KindClass::Texture, 3, false, false},
    {"TextureCube", KindClass::Texture, 2, true, false},   {"RWTexture1D", KindClass::Texture, 1, false, true},
    {"RWTexture2D", KindClass::Texture, 2, false, true},   {"RWTexture3D", KindClass::Texture, 3, false, true},
    {"RWTextureCube", KindClass::Texture, 2, true, true},  {"Sampler", KindClass::Sampler, 0, false, false},
    {"TextureSampler1D", KindClass::Texture, 1, false, false, true},
    {"TextureSampler2D", KindClass::Texture, 2, false, false, true},
    {"TextureSampler3D", KindClass::Texture, 3, false, false, true},
    {"TextureSamplerCube", KindClass::Texture, 2, true, false, true},
};

const KindInfo* findKind(std::string_view word) {
    for (const KindInfo& kind : kKinds)
        if (word == kind.name) return &kind;
    return nullptr;
}

// Kinds Slang's harness has that facet-run does not make: named in the error so the test's author knows.
constexpr const char* kUnsupportedKinds[] = {"AccelerationStructure", "RWTextureBuffer",
                                             "array", "specialize", "dynamic",
                                             "render_targets"};

Error unsupportedKind(std::string_view word, const DirectiveLocation& at) {
    for (const char* name : kUnsupportedKinds)
        if (word == name)
            return errorAt(at, "the TEST_INPUT form '" + std::string(word) + "' of Slang's harness is not supported by "
                               "facet-run");
    return errorAt(at, "unknown TEST_INPUT kind '" + std::string(word) +
                           "' (facet-run takes ubuffer, cbuffer, uniform, Texture1D/2D/3D/Cube, RWTexture1D/2D/3D/Cube, "
                           "Sampler, new T{...}, {...}, [...], numbers)");
}

Status parseBufferOption(DirectiveReader& in, std::string_view option, const DirectiveLocation& at, InputValue& value,
                         std::optional<uint32_t>& count) {
    if (option == "stride") {
        FACET_TRY(in.expect('=', "after option 'stride'"));
        Result<uint32_t> stride = parseCount(in, option);
        if (!stride.ok()) return stride.error();
        if (stride.value() % 4 != 0)
            return errorAt(at, "stride " + std::to_string(stride.value()) + " is not a multiple of 4 bytes");
        value.stride = stride.value();  // 0: an unstructured buffer (Slang's harness); the data is words either way
        return {};
    }
    if (option == "count") {
        FACET_TRY(in.expect('=', "after option 'count'"));
        Result<uint32_t> parsed = parseCount(in, option);
        if (!parsed.ok()) return parsed.error();
        count = parsed.value();
        return {};
    }
    if (option == "random")
        return errorAt(at, "ubuffer option 'random(...)': facet-run does not reproduce the numbers of Slang's random "
                           "generator; give the data with data=[...]");
    if (option == "counter" || option == "format")
        return errorAt(at, "ubuffer option '" + std::string(option) +
                               "' is not supported by facet-run (append/consume counters and typed buffers)");
    return errorAt(at, "unknown option '" + std::string(option) + "' of ubuffer (supported: data, stride, count)");
}

Status parseTextureOption(DirectiveReader& in, std::string_view option, const DirectiveLocation& at, TextureInput& texture) {
    if (option == "depth") {
        texture.depth = true;
        return {};
    }
    if (option == "size" || option == "arrayLength" || option == "mipMaps") {
        FACET_TRY(in.expect('=', ("after option '" + std::string(option) + "'").c_str()));
        Result<uint32_t> n = parseCount(in, option);
        if (!n.ok()) return n.error();
        (option == "size" ? texture.size : option == "arrayLength" ? texture.arrayLength : texture.mipMaps) = n.value();
        return {};
    }
    if (option == "content") {
        FACET_TRY(in.expect('=', "after option 'content'"));
        std::string_view content = in.word();
        // Slang's harness reads any other word as gradient; facet-run names the words it knows instead.
        if (content == "zero") texture.content = TextureContent::Zero;
        else if (content == "one") texture.content = TextureContent::One;
        else if (content == "chessboard") texture.content = TextureContent::ChessBoard;
        else if (content == "gradient") texture.content = TextureContent::Gradient;
        else return errorAt(at, "content must be zero, one, chessboard or gradient, found '" + std::string(content) + "'");
        return {};
    }
    if (option == "format") {
        FACET_TRY(in.expect('=', "after option 'format'"));
        texture.format = std::string(in.word());
        if (texture.format.empty()) return in.errorHere("expected a format name" + in.found());
        return {};
    }
    if (option == "sampleCount") {
        FACET_TRY(in.expect('=', "after option 'sampleCount'"));
        if (in.word() != "one") return errorAt(at, "multisampled textures (sampleCount) are not supported by facet-run");
        return {};
    }
    return errorAt(at, "unknown option '" + std::string(option) + "' of " + texture.kindName +
                           " (supported: size, content, format, mipMaps, arrayLength, depth)");
}

}  // namespace

bool isValueKindWord(std::string_view word) { return findKind(word) != nullptr; }

Result<InputValue> parseKindValue(DirectiveReader& in, std::string_view kindName, const DirectiveLocation& at) {
    const KindInfo* kind = findKind(kindName);
    if (!kind) return unsupportedKind(kindName, at);
    InputValue value;
    value.location = at;
    switch (kind->kindClass) {
        case KindClass::Buffer:
            value.kind = InputValue::Kind::StorageBuffer;
            value.stride = 4;
            break;
        case KindClass::Data:
            value.kind = kindName == "cbuffer" ? InputValue::Kind::UniformBlock : InputValue::Kind::UniformWords;
            break;
        case KindClass::Texture:
            value.kind = InputValue::Kind::Texture;
            value.texture.dimension = kind->dimension;
            value.texture.cube = kind->cube;
            value.texture.writable = kind->writable;
            value.texture.kindName = kind->name;
            value.texture.combined = kind->combined;
            break;
        case KindClass::Sampler:
            value.kind = InputValue::Kind::Sampler;
            break;
    }
    std::optional<uint32_t> count;
    if (in.accept('(')) {
        while (!in.accept(')')) {
            if (in.atEnd()) return in.errorHere("'" + std::string(kindName) + "(' has no closing ')'");
            DirectiveLocation optionAt = in.here();
            std::string_view option = in.word();
            if (option.empty()) return in.errorHere("expected an option of " + std::string(kindName) + in.found());
            if (option == "data" && (kind->kindClass == KindClass::Buffer || kind->kindClass == KindClass::Data)) {
                FACET_TRY(in.expect('=', "after option 'data'"));
                FACET_TRY(parseDataList(in, value.words));
            } else if (kind->kindClass == KindClass::Buffer) {
                FACET_TRY(parseBufferOption(in, option, optionAt, value, count));
            } else if (kind->kindClass == KindClass::Texture) {
                FACET_TRY(parseTextureOption(in, option, optionAt, value.texture));
            } else if (kind->kindClass == KindClass::Sampler && option == "depthCompare") {
                value.depthCompare = true;
            } else if (kind->kindClass == KindClass::Sampler && option == "filteringMode") {
                FACET_TRY(in.expect('=', "after option 'filteringMode'"));
                std::string_view mode = in.word();
                if (mode != "point" && mode != "linear")
                    return errorAt(optionAt, "filteringMode must be point or linear, found '" + std::string(mode) + "'");
                value.pointFiltering = mode == "point";
            } else {
                const char* supported = kind->kindClass == KindClass::Sampler ? "depthCompare, filteringMode" : "data";
                return errorAt(optionAt, "unknown option '" + std::string(option) + "' of " + std::string(kindName) +
                                             " (supported: " + supported + ")");
            }
            if (in.atEnd()) return in.errorHere("'" + std::string(kindName) + "(' has no closing ')'");
            if (in.peek() != ')') FACET_TRY(in.expect(',', "between options"));
        }
    }
    if (value.kind == InputValue::Kind::Texture && value.texture.size == 0)
        return errorAt(at, std::string(kindName) + " needs size=N (N > 0)");
    if (value.kind == InputValue::Kind::StorageBuffer) {
        if (count && value.stride == 0) return errorAt(at, "count=N needs a stride: the elements of stride=0 have no size");
        if (count) {  // count elements: the data, then zeros
            uint64_t wanted = uint64_t(*count) * value.stride / 4;
            if (value.words.size() > wanted)
                return errorAt(at, std::to_string(value.words.size()) + " data words do not fit in count=" +
                                       std::to_string(*count) + " elements of stride " + std::to_string(value.stride));
            value.words.resize(wanted, 0);
        }
    }
    return value;
}

namespace {

/// `{ value, name: value, ... }` after `new Type`, `new` or on its own.
Status parseFields(DirectiveReader& in, InputValue& object, uint32_t depth) {
    FACET_TRY(in.expect('{', "to start the fields"));
    while (!in.accept('}')) {
        if (in.atEnd()) return in.errorHere("the field list has no closing '}'");
        // `name: value` names the field (Slang's harness); a word followed by ':' is never a value.
        std::string fieldName;
        size_t saved = in.position();
        std::string_view word = in.word();
        if (!word.empty() && in.accept(':')) fieldName = std::string(word);
        else in.rewind(saved);
        Result<InputValue> field = parseValue(in, depth + 1);
        if (!field.ok()) return field.error();
        field.value().fieldName = fieldName;
        object.fields.push_back(std::move(field.value()));
        if (in.atEnd()) return in.errorHere("the field list has no closing '}'");
        if (in.peek() != '}') FACET_TRY(in.expect(',', "between fields"));
    }
    return {};
}

/// `[ value, value, ... ]`: array elements.
Status parseElements(DirectiveReader& in, InputValue& array, uint32_t depth) {
    FACET_TRY(in.expect('[', "to start the elements"));
    while (!in.accept(']')) {
        if (in.atEnd()) return in.errorHere("the element list has no closing ']'");
        Result<InputValue> element = parseValue(in, depth + 1);
        if (!element.ok()) return element.error();
        array.fields.push_back(std::move(element.value()));
        if (in.atEnd()) return in.errorHere("the element list has no closing ']'");
        if (in.peek() != ']') FACET_TRY(in.expect(',', "between elements"));
    }
    return {};
}

}  // namespace

Result<InputValue> parseValue(DirectiveReader& in, uint32_t depth) {
    if (depth > 32) return in.errorHere("values nested more than 32 deep");
    InputValue value;
    value.location = in.here();
    char first = in.peek();
    if (first == '{') {
        value.kind = InputValue::Kind::Object;
        FACET_TRY(parseFields(in, value, depth));
        return value;
    }
    if (first == '[') {
        value.kind = InputValue::Kind::Array;
        FACET_TRY(parseElements(in, value, depth));
        return value;
    }
    if (std::isdigit(static_cast<unsigned char>(first)) || first == '-' || first == '+' || first == '.') {
        value.kind = InputValue::Kind::UniformWords;
        std::string_view token = in.token();
        value.literal = std::string(token);
        Result<uint32_t> word = parseDataWord(token);
        if (!word.ok()) {
            // A 64-bit integer is kept for a 64-bit field (the binder checks the width it fills).
            std::string text(token);
            char* end = nullptr;
            errno = 0;
            if (text[0] == '-') (void)std::strtoll(text.c_str(), &end, 0);
            else (void)std::strtoull(text.c_str(), &end, 0);
            if (errno != 0 || end != text.c_str() + text.size()) return errorAt(value.location, word.error().message);
            value.words.push_back(uint32_t(std::strtoull(text.c_str(), nullptr, 0)));
            return value;
        }
        value.words.push_back(word.value());
        return value;
    }
    bool output = in.acceptWord("out");
    value.location = in.here();
    std::string_view kindName = in.word();
    if (kindName == "new") {
        if (output) return errorAt(value.location, "'out' applies to a ubuffer, not to an object");
        value.kind = InputValue::Kind::Object;
        if (in.peek() != '{') {
            value.typeName = in.typeName();
            if (value.typeName.empty()) return in.errorHere("expected a type name or '{' after 'new'" + in.found());
        }
        FACET_TRY(parseFields(in, value, depth));
        return value;
    }
    if (kindName.empty()) return in.errorHere("expected a value" + in.found());
    Result<InputValue> parsed = parseKindValue(in, kindName, value.location);
    if (!parsed.ok()) return parsed;
    if (output && parsed.value().kind != InputValue::Kind::StorageBuffer)
        return errorAt(value.location, "only a ubuffer can be 'out' (facet-run reads back buffers only)");
    parsed.value().output = output;
    return parsed;
}

}  // namespace facet::run
