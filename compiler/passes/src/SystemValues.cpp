// The table of system values. Slang's meanings: SV_VertexID and SV_InstanceID do not count the draw's first
// vertex and instance on Vulkan (gl_VertexIndex - gl_BaseVertex, gl_InstanceIndex - gl_BaseInstance; on GL
// gl_VertexID - gl_BaseVertex, and gl_InstanceID already excludes the base instance; a non-indexed GL draw's
// first vertex is counted, GL has no builtin for it), SV_VulkanVertexID / SV_VulkanInstanceID are the raw
// Vulkan indices; SV_Coverage is the sample mask; SV_DepthGreaterEqual / SV_DepthLessEqual write the depth
// with a conservative-depth layout.
#include "SystemValues.h"

namespace facet::compiler::passes {

namespace {

using ast::ScalarKind;

SystemValue make(const char* name, ScalarKind scalar, uint32_t size) {
    SystemValue v;
    v.name = name;
    v.scalar = scalar;
    v.size = size;
    return v;
}

}  // namespace

const SystemValue* findSystemValue(const std::string& s, ir::Stage stage, bool input, bool vulkan, std::string& why) {
    static const SystemValue kPosition = make("gl_Position", ScalarKind::Float, 4),
                             kFragCoord = make("gl_FragCoord", ScalarKind::Float, 4),
                             kDepth = make("gl_FragDepth", ScalarKind::Float, 1),
                             kGlobalId = make("gl_GlobalInvocationID", ScalarKind::UInt, 3),
                             kLocalId = make("gl_LocalInvocationID", ScalarKind::UInt, 3),
                             kGroupId = make("gl_WorkGroupID", ScalarKind::UInt, 3),
                             kLocalIndex = make("gl_LocalInvocationIndex", ScalarKind::UInt, 1),
                             kVertexIndex = make("gl_VertexIndex", ScalarKind::Int, 1),
                             kVertexId = make("gl_VertexID", ScalarKind::Int, 1),
                             kInstanceIndex = make("gl_InstanceIndex", ScalarKind::Int, 1),
                             kInstanceId = make("gl_InstanceID", ScalarKind::Int, 1),
                             kFrontFacing = make("gl_FrontFacing", ScalarKind::Bool, 1),
                             kSampleId = make("gl_SampleID", ScalarKind::Int, 1),
                             kPrimitiveId = make("gl_PrimitiveID", ScalarKind::Int, 1),
                             kViewIndex = [] {
                                 SystemValue v = make("gl_ViewIndex", ScalarKind::Int, 1);
                                 v.extension = "GL_EXT_multiview";
                                 return v;
                             }(),
                             kSampleMaskIn = [] {
                                 SystemValue v = make("gl_SampleMaskIn", ScalarKind::Int, 1);
                                 v.firstElement = true;
                                 return v;
                             }(),
                             kSampleMask = [] {
                                 SystemValue v = make("gl_SampleMask", ScalarKind::Int, 1);
                                 v.firstElement = true;
                                 return v;
                             }(),
                             kDepthGreater = [] {
                                 SystemValue v = make("gl_FragDepth", ScalarKind::Float, 1);
                                 v.redeclaration = "layout(depth_greater) out float gl_FragDepth;";
                                 return v;
                             }(),
                             kDepthLess = [] {
                                 SystemValue v = make("gl_FragDepth", ScalarKind::Float, 1);
                                 v.redeclaration = "layout(depth_less) out float gl_FragDepth;";
                                 return v;
                             }(),
                             kClip = [] {
                                 SystemValue v = make("gl_ClipDistance", ScalarKind::Float, 1);
                                 v.distances = true;
                                 return v;
                             }(),
                             kCull = [] {
                                 SystemValue v = make("gl_CullDistance", ScalarKind::Float, 1);
                                 v.distances = true;
                                 return v;
                             }(),
                             kRelativeVertex = [] {
                                 SystemValue v = make("gl_VertexIndex", ScalarKind::Int, 1);
                                 v.minus = "gl_BaseVertexARB";
                                 v.extension = "GL_ARB_shader_draw_parameters";
                                 return v;
                             }(),
                             kRelativeVertexGl = [] {
                                 // GL's gl_VertexID counts the base vertex of an indexed draw, as Vulkan's
                                 // gl_VertexIndex does: subtracted the same way (llvmpipe has the extension).
                                 SystemValue v = make("gl_VertexID", ScalarKind::Int, 1);
                                 v.minus = "gl_BaseVertexARB";
                                 v.extension = "GL_ARB_shader_draw_parameters";
                                 return v;
                             }(),
                             kRelativeInstance = [] {
                                 SystemValue v = make("gl_InstanceIndex", ScalarKind::Int, 1);
                                 v.minus = "gl_BaseInstanceARB";
                                 v.extension = "GL_ARB_shader_draw_parameters";
                                 return v;
                             }();
    const bool vs = stage == ir::Stage::Vertex, fs = stage == ir::Stage::Fragment, cs = stage == ir::Stage::Compute;
    if (s == "SV_POSITION") return vs && !input ? &kPosition : fs && input ? &kFragCoord : nullptr;
    if (s == "SV_DEPTH") return fs && !input ? &kDepth : nullptr;
    if (s == "SV_DEPTHGREATEREQUAL") return fs && !input ? &kDepthGreater : nullptr;
    if (s == "SV_DEPTHLESSEQUAL") return fs && !input ? &kDepthLess : nullptr;
    if (s == "SV_DISPATCHTHREADID") return cs && input ? &kGlobalId : nullptr;
    if (s == "SV_GROUPTHREADID") return cs && input ? &kLocalId : nullptr;
    if (s == "SV_GROUPID") return cs && input ? &kGroupId : nullptr;
    if (s == "SV_GROUPINDEX") return cs && input ? &kLocalIndex : nullptr;
    if (s == "SV_VERTEXID") return vs && input ? (vulkan ? &kRelativeVertex : &kRelativeVertexGl) : nullptr;
    if (s == "SV_INSTANCEID") return vs && input ? (vulkan ? &kRelativeInstance : &kInstanceId) : nullptr;
    if (s == "SV_VULKANVERTEXID") return vs && input ? (vulkan ? &kVertexIndex : &kVertexId) : nullptr;
    if (s == "SV_VULKANINSTANCEID") {
        if (vs && input && !vulkan) why = "GL has no raw instance index (gl_InstanceID excludes the base instance)";
        return vs && input && vulkan ? &kInstanceIndex : nullptr;
    }
    if (s == "SV_ISFRONTFACE") return fs && input ? &kFrontFacing : nullptr;
    if (s == "SV_SAMPLEINDEX") return fs && input ? &kSampleId : nullptr;
    if (s == "SV_PRIMITIVEID") return fs && input ? &kPrimitiveId : nullptr;
    if (s == "SV_COVERAGE") return fs ? (input ? &kSampleMaskIn : &kSampleMask) : nullptr;
    if (s == "SV_CLIPDISTANCE") return (vs && !input) || (fs && input) ? &kClip : nullptr;
    if (s == "SV_CULLDISTANCE") return (vs && !input) || (fs && input) ? &kCull : nullptr;
    if (s == "SV_VIEWID") {
        if (!vulkan && (vs || fs) && input) why = "the GL target has no view index (multiview is Vulkan's)";
        return (vs || fs) && input && vulkan ? &kViewIndex : nullptr;
    }
    return nullptr;
}

}  // namespace facet::compiler::passes
