#pragma once
// The GLSL back end: a fully specialized IR kernel plus its program's binding layout -> GLSL text, in two
// flavours. Vulkan: `#version 450`, `layout(set, binding)` from the layout, separate texture2D / sampler
// objects combined at each use. OpenGL: `#version 450 core`, UBO / SSBO / image bindings at the block's GL
// base plus its index, and one combined sampler2D per CombinedPair of the layout at its texture unit.
// Matrices follow docs/layout.md: HLSL floatRxC is GLSL matRxC (its columns are the HLSL rows), so
// mul(m, v) is `v * m`. The target passes (LegalizeResources, LegalizeEntryPoint, RemoveDeadCode) run on a
// private copy of the module; the caller's module is not changed.
#include <functional>
#include <string>

#include "facet/common/Result.h"
#include "facet/compiler/Diagnostics.h"
#include "facet/compiler/ir/Ir.h"
#include "facet/compiler/layout/ProgramBindingLayout.h"
#include "facet/compiler/targets/TextureSamplerUses.h"

namespace facet::compiler::targets {

enum class GlslFlavor { Vulkan, OpenGL };

/// A source location as a file name and line, for #line directives (empty file: no location).
struct GlslSourceLine {
    std::string file;
    uint32_t line = 0;
};

struct GlslEmitOptions {
    /// Set: a #line directive before each statement whose source line differs from the one before (-g), so
    /// glslang's messages and SPIR-V's OpLine name the .slang file. Vulkan GLSL names files
    /// (GL_GOOGLE_cpp_style_line_directive); GL GLSL numbers them, listed in a comment at the top.
    std::function<GlslSourceLine(SourceLoc)> lineOf;
};

/// The GLSL of `entry` (a function of `specialized`, which specializeEntryPoint made). Its stage is the
/// entry's (ir::Function::stage; set it before specializing when there is no attribute). Constructs the GLSL
/// targets cannot express yet are diagnostics (E0002 at their location) and an error result, never wrong code.
Result<std::string> emitGlsl(const ir::Module& specialized, const ir::Function& entry,
                             const layout::ProgramBindingLayout& bindings, GlslFlavor flavor,
                             DiagnosticSink& diagnostics, const GlslEmitOptions& options = {});

}  // namespace facet::compiler::targets
