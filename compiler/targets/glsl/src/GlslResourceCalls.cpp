// Resource methods and resource indexing: texture sampling (Vulkan: sampler2D(t, s) at the use; GL: the
// combined sampler of the pair), texelFetch and textureSize (Vulkan through
// GL_EXT_samplerless_texture_functions), storage images, structured and byte-address buffers (a `data`
// array in a std430 buffer block).
#include "GlslWriter.h"

namespace facet::compiler::targets {

namespace {

using RK = ast::ResourceKind;

bool isSampled(RK k) { return k <= RK::TextureCubeArray; }
bool isImage(RK k) { return k >= RK::RWTexture1D && k <= RK::RWTexture3D; }

/// Components of textureSize / imageSize.
uint32_t sizeComponents(RK k) {
    switch (k) {
        case RK::Texture1D:
        case RK::RWTexture1D:
            return 1;
        case RK::Texture1DArray:
        case RK::RWTexture1DArray:
        case RK::Texture2D:
        case RK::RWTexture2D:
        case RK::TextureCube:
            return 2;
        default:
            return 3;
    }
}

/// Components of a texel coordinate (array layer included).
uint32_t coordComponents(RK k) {
    switch (k) {
        case RK::Texture1D:
        case RK::RWTexture1D:
            return 1;
        case RK::Texture1DArray:
        case RK::RWTexture1DArray:
        case RK::Texture2D:
        case RK::RWTexture2D:
            return 2;
        case RK::TextureCubeArray:
            return 4;
        default:
            return 3;
    }
}

std::string resultSwizzle(const ir::Type* element) {
    const uint32_t n = element && element->kind == TypeKind::Vector ? element->cols : 1;
    return n == 4 ? "" : n == 3 ? ".xyz" : n == 2 ? ".xy" : ".x";
}

}  // namespace

std::string GlslWriter::resourceCall(const ir::Expr* e) {
    const ir::Expr* res = e->operands[0];
    const ir::Type* type = res->type;
    // A combined texture-sampler (Sampler2D) is its texture's shape; its sampling methods have no sampler
    // operand, so a null one stands in its place and the texture expression is the sampler2D itself.
    const bool combined = ast::isCombinedSampler(type->resource);
    const RK kind = ast::combinedTextureKind(type->resource);
    const std::string_view m = e->name;
    std::vector<ir::Expr*> withSampler;
    if (combined && (m.rfind("Sample", 0) == 0 || m.rfind("Gather", 0) == 0)) {
        withSampler = e->operands;
        withSampler.insert(withSampler.begin() + 1, nullptr);
    }
    const std::vector<ir::Expr*>& ops = withSampler.empty() ? e->operands : withSampler;
    auto arg = [&](size_t i) { return expr(ops[i]); };
    auto intCoord = [&](const std::string& value, const ir::Type* t, uint32_t n) {
        if (t->scalar == ScalarKind::Int) return value;
        return vectorTypeName(ScalarKind::Int, n, e->loc) + "(" + value + ")";
    };
    // The texture alone (texelFetch, textureSize) and the texture with a sampler.
    auto textureOnly = [&]() {
        if (combined) return expr(res);
        if (!vulkan()) return combinedSampler(res, nullptr, false, e->loc);
        needExtension("GL_EXT_samplerless_texture_functions");
        return expr(res);
    };
    auto sampled = [&](const ir::Expr* sampler, bool shadow) {
        if (combined) {
            // A GLSL sampler2D cannot compare: that takes a sampler2DShadow, which Sampler2D is not.
            if (shadow) return unsupported(e->loc, "comparison sampling (" + std::string(m) + ") of " + ast::typeName(type));
            return expr(res);
        }
        if (!vulkan()) return combinedSampler(res, sampler, shadow, e->loc);
        return textureTypeName(type, "sampler", shadow, e->loc) + "(" + expr(res) + ", " + expr(sampler) + ")";
    };

    if (isSampled(kind) || combined) {
        const std::string swizzle = resultSwizzle(type->element);
        auto withOffset = [&](const std::string& f, const std::string& fixed, size_t fixedCount, bool offsetLast) {
            if (ops.size() == fixedCount + 1) return f + "(" + fixed + ")";
            return f + "Offset(" + (offsetLast ? fixed + ", " + arg(fixedCount + 1) : fixed) + ")";
        };
        if (m == "Sample") return withOffset("texture", sampled(ops[1], false) + ", " + arg(2), 2, true) + swizzle;
        if (m == "SampleLevel")
            return withOffset("textureLod", sampled(ops[1], false) + ", " + arg(2) + ", " + arg(3), 3, true) + swizzle;
        if (m == "SampleGrad")
            return withOffset("textureGrad", sampled(ops[1], false) + ", " + arg(2) + ", " + arg(3) + ", " + arg(4), 4,
                              true) +
                   swizzle;
        if (m == "SampleBias") {
            if (ops.size() == 4)
                return "texture(" + sampled(ops[1], false) + ", " + arg(2) + ", " + arg(3) + ")" + swizzle;
            return "textureOffset(" + sampled(ops[1], false) + ", " + arg(2) + ", " + arg(4) + ", " + arg(3) + ")" +
                   swizzle;
        }
        if (m == "Gather") return withOffset("textureGather", sampled(ops[1], false) + ", " + arg(2), 2, true);
        if (m == "SampleCmp" || m == "SampleCmpLevelZero") {
            if (kind == RK::TextureCubeArray) return unsupported(e->loc, "comparison sampling of cube map arrays");
            const uint32_t n = coordComponents(kind);
            const std::string point =
                vectorTypeName(ScalarKind::Float, n + 1, e->loc) + "(" + arg(2) + ", " + arg(3) + ")";
            const std::string tex = sampled(ops[1], true);
            if (m == "SampleCmp") {
                if (ops.size() == 5) return "textureOffset(" + tex + ", " + point + ", " + arg(4) + ")";
                return "texture(" + tex + ", " + point + ")";
            }
            if (ops.size() == 5) return unsupported(e->loc, "SampleCmpLevelZero with an offset");
            if (kind == RK::Texture1D || kind == RK::Texture1DArray || kind == RK::Texture2D) return "textureLod(" + tex + ", " + point + ", 0.0)";
            const std::string zero = vectorTypeName(ScalarKind::Float,
                                                    sizeComponents(kind) == 2 && kind != RK::TextureCube ? 2
                                                    : kind == RK::TextureCube                            ? 3
                                                                                                         : 2,
                                                    e->loc) +
                                     "(0.0)";
            return "textureGrad(" + tex + ", " + point + ", " + zero + ", " + zero + ")";
        }
        if (m == "Load") {
            if (kind == RK::TextureCube || kind == RK::TextureCubeArray)
                return unsupported(e->loc, "Load on cube maps");
            const uint32_t n = coordComponents(kind);
            static const char kLetters[] = "xyzw";
            const std::string loc = operand(ops[1]);
            const std::string coords = intCoord(loc + "." + std::string(kLetters, n), ops[1]->type, n);
            const std::string lod = (ops[1]->type->scalar == ScalarKind::Int ? "" : std::string("int")) +
                                    (ops[1]->type->scalar == ScalarKind::Int ? loc + "." + kLetters[n]
                                                                             : "(" + loc + "." + kLetters[n] + ")");
            if (ops.size() == 3)
                return "texelFetchOffset(" + textureOnly() + ", " + coords + ", " + lod + ", " + arg(2) + ")" + swizzle;
            return "texelFetch(" + textureOnly() + ", " + coords + ", " + lod + ")" + swizzle;
        }
    }
    if (kind == RK::Buffer || kind == RK::RWBuffer) {
        // Texel buffers: samplerBuffer (texelFetch, textureSize) and imageBuffer (imageLoad, imageSize).
        const bool rw = kind == RK::RWBuffer;
        if (m == "Load")
            return std::string(rw ? "imageLoad(" : "texelFetch(") + expr(res) + ", " +
                   intCoord(arg(1), ops[1]->type, 1) + ")" + resultSwizzle(type->element);
        if (m == "GetDimensions" && ops.size() == 2)
            return "(" + expr(ops[1]) + " = " + typeName(ops[1]->type, e->loc) + "(" + (rw ? "imageSize(" : "textureSize(") +
                   expr(res) + ")))";
        return unsupported(e->loc, "the method " + std::string(m) + " of " + ast::typeName(type));
    }
    if (m == "GetDimensions") {
        const size_t outs = ops.size() - 1;
        std::string out = "(";
        auto asScalar = [&](const std::string& value, const ir::Expr* target) {
            return typeName(target->type, e->loc) + "(" + value + ")";
        };
        if (isSampled(kind) || isImage(kind)) {
            const uint32_t n = sizeComponents(kind);
            static const char kLetters[] = "xyz";
            const bool withMip = isSampled(kind) && outs == n + 2;
            if (outs != n && !withMip) return unsupported(e->loc, "this form of GetDimensions");
            const std::string tex = isImage(kind) ? expr(res) : textureOnly();
            const std::string size = isImage(kind)
                                         ? "imageSize(" + tex + ")"
                                         : "textureSize(" + tex + ", " + (withMip ? "int(" + arg(1) + ")" : "0") + ")";
            const size_t first = withMip ? 2 : 1;
            for (uint32_t i = 0; i < n; ++i) {
                if (out.size() > 1) out += ", ";
                out += expr(ops[first + i]) + " = " +
                       asScalar(size + (n == 1 ? "" : "." + std::string(1, kLetters[i])), ops[first + i]);
            }
            if (withMip)
                out += ", " + expr(ops.back()) + " = " + asScalar("textureQueryLevels(" + tex + ")", ops.back());
            return out + ")";
        }
        if (kind == RK::StructuredBuffer || kind == RK::RWStructuredBuffer) {
            out += expr(ops[1]) + " = " + asScalar(operand(res) + ".data.length()", ops[1]);
            if (outs == 2) {
                const passes::ResourceGlobal* r = nullptr;
                const ir::Expr* root = res->op == ExprOp::Index ? res->operands[0] : res;
                if (root->op == ExprOp::GlobalRef) r = m_resources.findResource(root->global);
                const layout::ProgramBlock* b = r ? m_bindings.findBlock(r->block) : nullptr;
                const layout::SlotLayout* slot = b ? b->layout.findSlot(r->slot) : nullptr;
                if (!slot || slot->resource.element.empty()) return unsupported(e->loc, "the stride of this buffer");
                const layout::TypeLayout& element = slot->resource.element[0];
                const uint32_t stride = layout::alignUp(element.size, element.alignment);
                out += ", " + expr(ops[2]) + " = " + asScalar(std::to_string(stride) + "u", ops[2]);
            }
            return out + ")";
        }
        if (kind == RK::ByteAddressBuffer || kind == RK::RWByteAddressBuffer)
            return out + expr(ops[1]) + " = " + asScalar("uint(" + operand(res) + ".data.length()) * 4u", ops[1]) + ")";
        return unsupported(e->loc, "GetDimensions on " + ast::typeName(type));
    }
    if (kind == RK::StructuredBuffer || kind == RK::RWStructuredBuffer) {
        if (m == "Load") return operand(res) + ".data[" + arg(1) + "]";
    }
    if (kind == RK::ByteAddressBuffer || kind == RK::RWByteAddressBuffer) {
        const std::string word = "(" + operand(ops[1]) + " >> 2)";
        auto element = [&](uint32_t i) {
            return operand(res) + ".data[" + word + (i ? " + " + std::to_string(i) + "u" : "") + "]";
        };
        for (uint32_t n = 1; n <= 4; ++n) {
            const std::string suffix = n == 1 ? "" : std::to_string(n);
            if (m == "Load" + suffix) {
                if (n == 1) return element(0);
                std::string out = vectorTypeName(ScalarKind::UInt, n, e->loc) + "(";
                for (uint32_t i = 0; i < n; ++i) out += (i ? ", " : "") + element(i);
                return out + ")";
            }
            if (m == "Store" + suffix) {
                if (n == 1) return element(0) + " = " + arg(2);
                static const char kLetters[] = "xyzw";
                std::string out = "(";
                for (uint32_t i = 0; i < n; ++i)
                    out += (i ? ", " : "") + element(i) + " = " + operand(ops[2]) + "." + kLetters[i];
                return out + ")";
            }
        }
        if (m.rfind("Interlocked", 0) == 0) {
            static const std::pair<const char*, const char*> kAtomics[] = {{"InterlockedAdd", "atomicAdd"},
                                                                           {"InterlockedMin", "atomicMin"},
                                                                           {"InterlockedMax", "atomicMax"},
                                                                           {"InterlockedAnd", "atomicAnd"},
                                                                           {"InterlockedOr", "atomicOr"},
                                                                           {"InterlockedXor", "atomicXor"},
                                                                           {"InterlockedExchange", "atomicExchange"}};
            for (const auto& [hlsl, glsl] : kAtomics)
                if (m == hlsl) {
                    const std::string call = std::string(glsl) + "(" + element(0) + ", " + arg(2) + ")";
                    return ops.size() == 4 ? arg(3) + " = " + call : call;
                }
        }
    }
    if (isImage(kind) && m == "Load") {
        const uint32_t n = coordComponents(kind);
        return "imageLoad(" + expr(res) + ", " + intCoord(arg(1), ops[1]->type, n) + ")" + resultSwizzle(type->element);
    }
    return unsupported(e->loc, "the method " + std::string(m) + " of " + ast::typeName(type));
}

std::string GlslWriter::resourceIndex(const ir::Expr* e, const ir::Expr* assign, const std::string* storedText) {
    const ir::Expr* res = e->operands[0];
    const ir::Type* type = res->type;
    const RK kind = ast::combinedTextureKind(type->resource);
    if (kind == RK::StructuredBuffer || kind == RK::RWStructuredBuffer)
        return operand(res) + ".data[" + expr(e->operands[1]) + "]";
    const ir::Type* indexType = e->operands[1]->type;
    const uint32_t n = indexType->kind == TypeKind::Vector ? indexType->cols : 1;
    if (kind == RK::Buffer) {
        const std::string at = indexType->scalar == ScalarKind::Int ? expr(e->operands[1]) : "int(" + expr(e->operands[1]) + ")";
        return "texelFetch(" + expr(res) + ", " + at + ")" + resultSwizzle(type->element);
    }
    const std::string coord = indexType->scalar == ScalarKind::Int
                                  ? expr(e->operands[1])
                                  : vectorTypeName(ScalarKind::Int, n, e->loc) + "(" + expr(e->operands[1]) + ")";
    if (isImage(kind) || kind == RK::RWBuffer) {
        if (!assign && !storedText) return "imageLoad(" + expr(res) + ", " + coord + ")" + resultSwizzle(type->element);
        const ir::Type* element = type->element;
        const uint32_t w = element->kind == TypeKind::Vector ? element->cols : 1;
        std::string value = storedText ? *storedText : expr(assign);
        if (w != 4) {
            const std::string zero = element->scalar == ScalarKind::Float  ? "0.0"
                                     : element->scalar == ScalarKind::UInt ? "0u"
                                                                           : "0";
            std::string padded = vectorTypeName(element->scalar, 4, e->loc) + "(" + value;
            for (uint32_t i = w; i < 4; ++i) padded += ", " + zero;
            value = padded + ")";
        }
        return "imageStore(" + expr(res) + ", " + coord + ", " + value + ")";
    }
    if (ast::isCombinedSampler(type->resource))
        return "texelFetch(" + expr(res) + ", " + coord + ", 0)" + resultSwizzle(type->element);
    if (isSampled(kind)) {
        if (!vulkan())
            return "texelFetch(" + combinedSampler(res, nullptr, false, e->loc) + ", " + coord + ", 0)" +
                   resultSwizzle(type->element);
        needExtension("GL_EXT_samplerless_texture_functions");
        return "texelFetch(" + expr(res) + ", " + coord + ", 0)" + resultSwizzle(type->element);
    }
    return unsupported(e->loc, "indexing " + ast::typeName(type));
}

}  // namespace facet::compiler::targets
