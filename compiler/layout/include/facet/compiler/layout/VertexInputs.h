#pragma once
// The vertex entry point's inputs as reflection: what a host needs to describe its vertex buffers to the
// pipeline (location, type, semantic) without repeating the shader's numbering. The numbering is
// LegalizeEntryPoint's (passes/LegalizeEntryPoint.h): non-system-value inputs get locations in declaration
// order, parameters first and then the fields of struct parameters depth first, a matrix taking one location per
// row and an array one per element; system values (SV_VertexID, SV_InstanceID) are builtins and not listed.
#include <string>
#include <vector>

#include "facet/compiler/sema/SemanticChecker.h"

namespace facet::compiler::layout {

struct VertexInput {
    std::string name;      // the leaf's path: a parameter's name, or for a struct parameter the field's ("position";
                           // nested fields joined with dots, "surface.uv")
    std::string semantic;  // as written ("POSITION", "TEXCOORD0"), or empty
    uint32_t location = 0;
    uint32_t locationCount = 1;  // a matrix: its rows; an array: elements times its element's count
    ast::Type* type = nullptr;   // the concrete type of the leaf (scalar, vector, matrix or array of them)
    ast::ScalarKind scalar = ast::ScalarKind::Float;  // its element's scalar kind
    uint32_t components = 1;     // scalar 1, vector its size, matrix its columns (one row per location)
};

/// The inputs of `entry` read as a vertex shader, with its generic parameters replaced by `genericArgs`.
std::vector<VertexInput> vertexInputs(const ast::FuncDecl& entry, SemanticChecker& checker,
                                      const std::vector<ast::GenericArg>& genericArgs = {});

}  // namespace facet::compiler::layout
