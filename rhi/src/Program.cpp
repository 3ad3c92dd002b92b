#include "facet/rhi/Program.h"

namespace facet::rhi {

ShaderProgram::ShaderProgram(Device& device, ProgramDesc desc) : DeviceChild(device), m_desc(std::move(desc)) {
    // GL flattens every block into per-class ranges laid end to end in block order (docs/parameter-blocks.md).
    std::array<uint32_t, size_t(GlBindingClass::Count)> next{};
    for (const Ref<BlockLayout>& layout : m_desc.blocks) {
        m_glBases.push_back(next);
        for (size_t c = 0; c < next.size(); ++c) next[c] += layout->glRangeSize(GlBindingClass(c));
    }
}

bool ShaderProgram::isCompute() const {
    return m_desc.stages.size() == 1 && m_desc.stages[0].stage == ShaderStage::Compute;
}

}  // namespace facet::rhi
