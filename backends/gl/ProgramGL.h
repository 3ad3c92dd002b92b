#pragma once
// A linked GL program (one per ShaderProgram, shared by every pipeline made from it) and the trivial GL block
// layout. The binding of each block comes from the neutral ShaderProgram::glBase, copied into a fixed array
// for the replay's per-draw path.
#include "DeviceGL.h"
#include "facet/rhi/BlockLayout.h"
#include "facet/rhi/CommandEncoder.h"
#include "facet/rhi/Program.h"

namespace facet::rhi::gl {

class BlockLayoutGL final : public BlockLayout {
public:
    BlockLayoutGL(Device& device, const BlockLayoutDesc& desc) : BlockLayout(device, desc) {}
};

class ProgramGL final : public ShaderProgram {
public:
    /// Compiles every stage and links. A compile failure names the stage and carries the driver's log.
    static Result<Ref<ShaderProgram>> create(DeviceGL& device, const ProgramDesc& desc);
    ProgramGL(DeviceGL& device, const ProgramDesc& desc, GLuint name);
    ~ProgramGL() override;

    GLuint name() const { return m_name; }
    /// First binding of block `index` in each GlBindingClass.
    const uint32_t* bases(uint32_t index) const { return m_bases[index]; }
    /// Some block has a writable storage buffer or a storage image: shader writes need a memory barrier
    /// before later commands read them.
    bool writesStorage() const { return m_writesStorage; }
    /// How many gl_ClipDistance elements the vertex stage writes (its `out float gl_ClipDistance[N];`). GL
    /// clips by a distance only while GL_CLIP_DISTANCEi is enabled, Vulkan whenever the shader declares it:
    /// the replay enables exactly these, so both clip alike.
    uint32_t clipDistances() const { return m_clipDistances; }

private:
    GLuint m_name;
    bool m_writesStorage = false;
    uint32_t m_clipDistances = 0;
    uint32_t m_bases[kMaxBlocks][size_t(GlBindingClass::Count)] = {};
};

}  // namespace facet::rhi::gl
