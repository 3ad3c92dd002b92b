#pragma once
// The blocks of a program and where each sits (docs/parameter-blocks.md, docs/layout.md): the loose global
// parameters form an implicit block that comes first when there are any, then the global ParameterBlocks in
// declaration order, then the entry point's ParameterBlock parameters, then nested sub-blocks. Block i is Vulkan
// descriptor set i; on GL each block's range of every binding class starts where the previous block's ended.
#include <string>
#include <vector>

#include "facet/compiler/layout/BlockBindingLayout.h"

namespace facet::compiler::layout {

/// The name of the implicit block of loose parameters (Slang's name for it).
inline constexpr const char* kLooseBlockName = "$Globals";

/// A shader parameter: a global variable or `cbuffer`, or a uniform entry-point parameter, with its concrete type.
struct ShaderParameter {
    std::string name;
    ast::Type* type = nullptr;  // null for a cbuffer
    ast::ModifierSet modifiers;
    bool isCBuffer = false;
    std::vector<FieldInfo> cbufferFields;  // a cbuffer's members, laid out std140 as one uniform buffer
    int entryPoint = -1;  // a uniform parameter of an entry point: the entry's index in the program; -1: a global
    /// An interface-typed parameter specialized to a concrete type: its data follows the ordinary loose data
    /// of its scope (Slang's "pending" data of existential parameters).
    bool pendingData = false;
    SourceSpan span;      // its name in the source (layout refusals are reported there)
};

/// The shader parameters a module declares, in declaration order (namespaces included): globals that are not
/// `static`, `const` or `groupshared`, and cbuffers. Types are the checker's (call after checkModule).
std::vector<ShaderParameter> globalParameters(const ast::ModuleDecl& module);
/// An entry point's uniform parameters (written `uniform`, or of a resource or block type), in order, with the
/// entry point's generic parameters replaced by `genericArgs` (in the order of its generic parameter list) and
/// associated types normalised (`ParameterBlock<M.Pattern>` with M = TexturedLambertian is
/// `ParameterBlock<Lambertian>`).
std::vector<ShaderParameter> entryPointParameters(const ast::FuncDecl& entry, SemanticChecker& checker,
                                                  const std::vector<ast::GenericArg>& genericArgs = {});

struct ProgramBlock {
    std::string parameterName;  // the global or parameter ("gCamera"); a sub-block's path ("scene.material")
    BlockBindingLayout layout;
    int parent = -1;     // a sub-block: the index of its parent block
    bool loose = false;  // the implicit block of loose parameters
    uint32_t vkSet = 0;
    uint32_t glBase[kGlBindingClassCount] = {};  // first index of the block's range in each GL class
    int entryPoint = -1;  // a top-level block that is an entry point's parameter: the entry's index; else -1
    /// The loose block: for each field of layout.data (one per loose parameter), the entry point whose uniform
    /// parameter it is, or -1 for a global. Reflection lists entry parameters under their entry point.
    std::vector<int> fieldEntryPoints;
    uint32_t glBaseOf(GlBindingClass c) const { return glBase[size_t(c)]; }
};

struct ProgramBindingLayout {
    std::vector<ProgramBlock> blocks;
    uint32_t glTotal[kGlBindingClassCount] = {};  // indices of each GL class the whole program uses
    const ProgramBlock* findBlock(std::string_view parameterName) const;
};

/// Lays out a program's parameters: `globals` (from every loaded module, in load order) and the entry point's
/// `entryParams`. Loose entry-point parameters join the implicit block after the loose globals. `uses` is the
/// union of texture-sampler uses of the loaded code.
Result<ProgramBindingLayout> layoutProgram(const std::vector<ShaderParameter>& globals,
                                           const std::vector<ShaderParameter>& entryParams, TypeLayoutBuilder& builder,
                                           const TextureSamplerUses& uses = {});

}  // namespace facet::compiler::layout
