#pragma once
// Puts the values of a test's //TEST_INPUT directives where the program's reflected layout says they go, before
// anything exists on a device: plain data as bytes at field offsets (a block's uniform data, or a uniform
// buffer's contents), buffers as the words of the slot element they fill, textures and samplers as the
// descriptions of the ones the device half makes. Names are resolved like the shader
// resolves them: a ParameterBlock parameter and its fields, a loose global (the `$Globals` block: uniforms,
// buffers, cbuffers, ConstantBuffer<T>), or a member of a cbuffer (cbuffer members are globals).
#include <cstdint>
#include <string>
#include <vector>

#include "TestDirectives.h"
#include "facet/common/Result.h"
#include "facet/compiler/layout/ProgramBindingLayout.h"

namespace facet::run {

/// What one slot element receives: a storage buffer's initial words, or a uniform buffer's contents.
struct SlotContents {
    bool set = false;
    bool output = false;  // a storage buffer marked `out`: read back and printed
    std::vector<uint32_t> words;
    /// A storage buffer: how many of `words` the directive gave (the rest pads to a whole element) and are
    /// printed when `out`; 0 means all of them.
    size_t givenWords = 0;
    /// A texture or storage image, as the directive described it (TestDirectives.h).
    bool texture = false;
    TextureInput textureInput;
    /// A sampler: Slang's harness default (linear filtering, wrap addressing), or a comparison sampler.
    bool sampler = false;
    bool depthCompare = false;
    bool pointFiltering = false;
    std::string location;  // the directive's file:line:col, for errors found on the device
};

/// Everything the directives put into one block of the program.
struct BlockContents {
    const compiler::layout::ProgramBlock* block = nullptr;
    std::vector<uint8_t> uniformData;              // the block's uniformSize bytes (std140)
    std::vector<std::vector<SlotContents>> slots;  // [slot][element]
};

/// One `out` buffer, in directive order: where it is bound and what to call it in messages.
struct OutputBuffer {
    uint32_t block = 0;
    uint32_t slot = 0;
    uint32_t element = 0;
    std::string name;
    const compiler::layout::TypeLayout* resource = nullptr;  // the buffer's reflected node (its element type)
};

class InputBinder {
public:
    /// The binder keeps a pointer to `program`, which must outlive it.
    explicit InputBinder(const compiler::layout::ProgramBindingLayout& program);

    /// Resolves the directive's name and writes its value; errors carry the directive's file:line:col.
    Status apply(const InputDirective& directive);
    /// Fails, naming it, for the first slot no directive filled (or of a kind facet-run cannot fill).
    Status checkComplete() const;

    const std::vector<BlockContents>& blocks() const { return m_blocks; }
    const std::vector<OutputBuffer>& outputs() const { return m_outputs; }

private:
    struct Place;
    Result<Place> resolve(const std::string& name) const;
    Result<Place> blockRoot(uint32_t block) const;
    Result<Place> enterField(const Place& at, const std::string& field) const;
    Result<Place> enterIndex(const Place& at, uint32_t index) const;
    Result<Place> enterContainer(const Place& at) const;
    Result<uint32_t> slotAt(const Place& at, compiler::layout::SlotKind kind) const;
    Status write(const Place& at, const InputValue& value);
    Status writeBuffer(const Place& at, const InputValue& value);
    Status writeTexture(const Place& at, const InputValue& value);
    Status writeSampler(const Place& at, const InputValue& value);
    Status writeArray(const Place& at, const InputValue& value);
    Status writeUniformBlock(const Place& at, const InputValue& value);
    Status writeObject(const Place& at, const InputValue& value);
    /// Raw words at the place's offset; `room` is how many bytes the place holds.
    Status writeData(const Place& at, const std::vector<uint32_t>& words, uint32_t room);
    Status writeBytes(const Place& at, const void* bytes, uint64_t size, uint32_t room);
    /// A number written in the object form, at the width of the scalar it fills (2, 4 or 8 bytes).
    Status writeLiteral(const Place& at, const InputValue& value, uint32_t bytes, bool floating);
    std::string knownNames() const;

    const compiler::layout::ProgramBindingLayout& m_program;
    std::vector<BlockContents> m_blocks;
    std::vector<OutputBuffer> m_outputs;
};

}  // namespace facet::run
