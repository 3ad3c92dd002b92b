#include "WordPrinter.h"

#include <cstdio>
#include <cstring>

#include "facet/compiler/sema/Type.h"

namespace facet::run {

std::vector<uint32_t> wordsOf(const std::vector<uint8_t>& bytes) {
    std::vector<uint32_t> words((bytes.size() + 3) / 4, 0);
    for (size_t i = 0; i < bytes.size(); ++i) words[i / 4] |= uint32_t(bytes[i]) << (8 * (i % 4));
    return words;
}

std::string formatWords(const std::vector<uint32_t>& words) {
    std::string text;
    text.reserve(words.size() * 9);
    char line[16];
    for (uint32_t word : words) {
        std::snprintf(line, sizeof line, "%08X\n", word);
        text += line;
    }
    return text;
}

}  // namespace facet::run

namespace facet::run {

namespace {

using compiler::ast::ScalarKind;

/// The scalar type Slang's harness prints a buffer's elements as: the element's, for a scalar, vector or
/// matrix element; none for structs, arrays and untyped (byte-address) buffers.
const compiler::ast::Type* elementScalarType(const compiler::layout::TypeLayout* resource) {
    if (!resource || resource->element.empty() || !resource->element[0].type) return nullptr;
    const compiler::ast::Type* type = resource->element[0].type;
    using compiler::ast::TypeKind;
    if (type->kind == TypeKind::Scalar || type->kind == TypeKind::Vector || type->kind == TypeKind::Matrix) return type;
    return nullptr;
}

/// Slang's name of a scalar type in the "type: " line (TypeTextUtil::getScalarTypeName); empty for the
/// 8- and 16-bit integers, which it has no name for.
const char* slangScalarName(ScalarKind kind) {
    switch (kind) {
        case ScalarKind::Bool: return "bool";
        case ScalarKind::Half: return "half";
        case ScalarKind::UInt: return "uint32_t";
        case ScalarKind::Int: return "int32_t";
        case ScalarKind::Int64: return "int64_t";
        case ScalarKind::UInt64: return "uint64_t";
        case ScalarKind::Float: return "float";
        case ScalarKind::Double: return "double";
        default: return "";
    }
}

float halfToFloat(uint16_t half) {
    const uint32_t sign = uint32_t(half & 0x8000u) << 16;
    uint32_t exponent = (half >> 10) & 0x1Fu;
    uint32_t mantissa = half & 0x3FFu;
    uint32_t bits;
    if (exponent == 0x1F) {
        bits = sign | 0x7F800000u | (mantissa << 13);
    } else if (exponent == 0) {
        if (mantissa == 0) {
            bits = sign;
        } else {  // subnormal: normalize
            int shift = 0;
            while (!(mantissa & 0x400u)) {
                mantissa <<= 1;
                ++shift;
            }
            bits = sign | (uint32_t(127 - 15 + 1 - shift) << 23) | ((mantissa & 0x3FFu) << 13);
        }
    } else {
        bits = sign | ((exponent + 127 - 15) << 23) | (mantissa << 13);
    }
    float value;
    std::memcpy(&value, &bits, 4);
    return value;
}

}  // namespace

std::string formatSlangText(const std::vector<uint32_t>& words, const compiler::layout::TypeLayout* resource,
                            bool usingType) {
    std::string text;
    char line[64];
    const compiler::ast::Type* scalar = usingType ? elementScalarType(resource) : nullptr;
    auto hexWords = [&]() {
        for (uint32_t word : words) {
            std::snprintf(line, sizeof line, "%X\n", word);
            text += line;
        }
    };
    if (!scalar) {
        hexWords();
        return text;
    }
    text += std::string("type: ") + slangScalarName(scalar->scalar) + "\n";
    auto word64 = [&](size_t i) { return uint64_t(words[i]) | (uint64_t(i + 1 < words.size() ? words[i + 1] : 0) << 32); };
    switch (scalar->scalar) {
        case ScalarKind::Float:
            for (uint32_t word : words) {
                float value;
                std::memcpy(&value, &word, 4);
                std::snprintf(line, sizeof line, "%f\n", double(value));
                text += line;
            }
            break;
        case ScalarKind::Int:
            for (uint32_t word : words) {
                std::snprintf(line, sizeof line, "%i\n", int32_t(word));
                text += line;
            }
            break;
        case ScalarKind::UInt:
            for (uint32_t word : words) {
                std::snprintf(line, sizeof line, "%u\n", word);
                text += line;
            }
            break;
        case ScalarKind::Half:
            for (uint32_t word : words)
                for (uint16_t half : {uint16_t(word), uint16_t(word >> 16)}) {
                    std::snprintf(line, sizeof line, "%f\n", double(halfToFloat(half)));
                    text += line;
                }
            break;
        case ScalarKind::Double:
        case ScalarKind::Int64:
        case ScalarKind::UInt64:
            for (size_t i = 0; i + 1 < words.size() + 1; i += 2) {
                const uint64_t bits = word64(i);
                if (scalar->scalar == ScalarKind::Double) {
                    double value;
                    std::memcpy(&value, &bits, 8);
                    std::snprintf(line, sizeof line, "%f\n", value);
                } else if (scalar->scalar == ScalarKind::Int64) {
                    std::snprintf(line, sizeof line, "%lld\n", static_cast<long long>(bits));
                } else {
                    std::snprintf(line, sizeof line, "%llu\n", static_cast<unsigned long long>(bits));
                }
                text += line;
            }
            break;
        default:  // bool and the small integers: hex words, as Slang's harness prints them
            hexWords();
            break;
    }
    return text;
}

}  // namespace facet::run
