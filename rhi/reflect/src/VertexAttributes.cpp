// vertexAttributes: a program's reflected vertex inputs matched to where the host keeps them (ReflectedProgram.h).
#include <cctype>
#include <string_view>

#include "facet/rhi/reflect/ReflectedProgram.h"

namespace facet::rhi::reflect {

namespace {

namespace ast = compiler::ast;

bool sameIgnoringCase(std::string_view a, std::string_view b) {
    if (a.size() != b.size()) return false;
    for (size_t i = 0; i < a.size(); ++i)
        if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i])))
            return false;
    return true;
}

/// Whether a buffer of `format` feeds an input of `components` elements of `scalar` exactly (no dropped or
/// defaulted components, no float read as an integer).
bool formatFits(VertexFormat format, ast::ScalarKind scalar, uint32_t components) {
    switch (format) {
        case VertexFormat::Float: return scalar == ast::ScalarKind::Float && components == 1;
        case VertexFormat::Float2: return scalar == ast::ScalarKind::Float && components == 2;
        case VertexFormat::Float3: return scalar == ast::ScalarKind::Float && components == 3;
        case VertexFormat::Float4:
        case VertexFormat::UByte4Norm: return scalar == ast::ScalarKind::Float && components == 4;
        case VertexFormat::Uint: return scalar == ast::ScalarKind::UInt && components == 1;
        case VertexFormat::Uint2: return scalar == ast::ScalarKind::UInt && components == 2;
        case VertexFormat::Uint4: return scalar == ast::ScalarKind::UInt && components == 4;
    }
    return false;
}

std::string typeNameOf(const compiler::layout::VertexInput& input) {
    std::string name = ast::scalarName(input.scalar);
    return input.components > 1 ? name + std::to_string(input.components) : name;
}

}  // namespace

Result<std::vector<VertexAttributeDesc>> vertexAttributes(const ReflectedProgram& program,
                                                          const std::vector<HostVertexAttribute>& host) {
    if (program.compute) return makeError("vertexAttributes: a compute program has no vertex inputs");
    std::vector<VertexAttributeDesc> attributes;
    for (const compiler::layout::VertexInput& input : program.vertexInputs) {
        const std::string& key = input.semantic.empty() ? input.name : input.semantic;
        const std::string what = "vertex input '" + input.name + "'" +
                                 (input.semantic.empty() ? "" : " : " + input.semantic) + " (location " +
                                 std::to_string(input.location) + ")";
        if (input.locationCount != 1)
            return makeError(what + " takes " + std::to_string(input.locationCount) +
                             " locations; matrix and array vertex inputs are not supported by the RHI yet");
        const HostVertexAttribute* match = nullptr;
        for (const HostVertexAttribute& h : host)
            if (sameIgnoringCase(h.semantic, key)) match = &h;
        if (!match) return makeError(what + ": the host provides no vertex attribute named '" + key + "'");
        if (!formatFits(match->format, input.scalar, input.components))
            return makeError(what + " is a " + typeNameOf(input) + ", which the host's " +
                             std::string(vertexFormatName(match->format)) + " attribute does not hold");
        attributes.push_back({input.location, match->bufferIndex, match->format, match->offset});
    }
    return attributes;
}

}  // namespace facet::rhi::reflect
