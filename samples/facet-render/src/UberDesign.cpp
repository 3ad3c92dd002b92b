// Placeholder while shaderlib/designs/uber.slang is written (replaced in this session).
#include "facet/render/ShadingDesign.h"

namespace facet::render {
namespace {
class UberDesign final : public ShadingDesign {
public:
    DesignKind kind() const override { return DesignKind::Uber; }
    uint32_t variantCount() const override { return 0; }
    Status load() override { return makeError("uber design: not written yet"); }
    Status encodeFrame(rhi::CommandEncoder&, const FrameView&) override { return makeError("not written yet"); }
};
}  // namespace
std::unique_ptr<ShadingDesign> createUberDesign(DesignContext&) { return std::make_unique<UberDesign>(); }
}  // namespace facet::render
