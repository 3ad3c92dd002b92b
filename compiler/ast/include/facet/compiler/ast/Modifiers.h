#pragma once
// Declaration modifiers (keywords written before a declaration or parameter). They are kept as a bit set for
// the checker's quick tests and, in the order written, with their locations for its diagnostics.
#include <cstdint>
#include <string_view>

#include "facet/compiler/ast/Node.h"

namespace facet::compiler::ast {

// X(Name, spelling). The primitive and mesh-output modifiers (point ... payload) are recognised on
// parameters only, where HLSL allows them, since they are common variable names elsewhere.
#define FACET_AST_MODIFIERS(X)              \
    X(Static, "static")                     \
    X(Const, "const")                       \
    X(Uniform, "uniform")                   \
    X(Groupshared, "groupshared")           \
    X(In, "in")                             \
    X(Out, "out")                           \
    X(InOut, "inout")                       \
    X(Precise, "precise")                   \
    X(NoInterpolation, "nointerpolation")   \
    X(Linear, "linear")                     \
    X(Centroid, "centroid")                 \
    X(NoPerspective, "noperspective")       \
    X(Sample, "sample")                     \
    X(RowMajor, "row_major")                \
    X(ColumnMajor, "column_major")          \
    X(Inline, "inline")                     \
    X(Public, "public")                     \
    X(Private, "private")                   \
    X(Internal, "internal")                 \
    X(Extern, "extern")                     \
    X(Export, "export")                     \
    X(Exported, "__exported")               \
    X(Volatile, "volatile")                 \
    X(Shared, "shared")                     \
    X(GloballyCoherent, "globallycoherent") \
    X(Unorm, "unorm")                       \
    X(Snorm, "snorm")                       \
    X(Override, "override")                 \
    X(NoDiff, "no_diff")                    \
    X(Point, "point")                       \
    X(Line, "line")                         \
    X(Triangle, "triangle")                 \
    X(LineAdj, "lineadj")                   \
    X(TriangleAdj, "triangleadj")           \
    X(Vertices, "vertices")                 \
    X(Indices, "indices")                   \
    X(Primitives, "primitives")             \
    X(Payload, "payload")

enum class ModifierKind : uint8_t {
#define FACET_AST_MODIFIER_ENUM(name, spelling) name,
    FACET_AST_MODIFIERS(FACET_AST_MODIFIER_ENUM)
#undef FACET_AST_MODIFIER_ENUM
        Count
};
static_assert(unsigned(ModifierKind::Count) <= 64, "modifiers are a 64-bit set");

std::string_view modifierSpelling(ModifierKind kind);
/// The modifier spelled `word`; false when it is not one.
bool modifierFromSpelling(std::string_view word, ModifierKind& out);
/// True for the modifiers recognised on parameters only (primitive types of geometry shaders, mesh outputs).
bool isParameterOnlyModifier(ModifierKind kind);

struct WrittenModifier {
    ModifierKind kind;
    SourceLoc loc;
};

struct ModifierSet {
    uint64_t mask = 0;
    ArenaSpan<WrittenModifier> written;  // in source order, duplicates included

    bool has(ModifierKind kind) const { return (mask >> unsigned(kind)) & 1u; }
    bool empty() const { return mask == 0; }
    /// Where `kind` was written (invalid when it was not).
    SourceLoc locationOf(ModifierKind kind) const {
        for (const WrittenModifier& m : written)
            if (m.kind == kind) return m.loc;
        return {};
    }
};

}  // namespace facet::compiler::ast
