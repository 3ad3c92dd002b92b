// The ray-tracing module's text (see RayTracingModule.h), after Slang's core-module declarations of the DXR
// API: the ray description, the intrinsic-triangle hit attributes, the ray flags and hit kinds, the
// ray-generation / hit / miss shader functions and inline ray queries. The bodies only make the declarations
// check and lower; code generation never emits them (every function carries [__facetRayTracing], and a call of
// one is E0002).
#include "facet/compiler/sema/RayTracingModule.h"

#include <algorithm>
#include <vector>

namespace facet::compiler::sema {

namespace {

constexpr std::string_view kSource = R"slang(
static const uint RAY_FLAG_NONE = 0x00;
static const uint RAY_FLAG_FORCE_OPAQUE = 0x01;
static const uint RAY_FLAG_FORCE_NON_OPAQUE = 0x02;
static const uint RAY_FLAG_ACCEPT_FIRST_HIT_AND_END_SEARCH = 0x04;
static const uint RAY_FLAG_SKIP_CLOSEST_HIT_SHADER = 0x08;
static const uint RAY_FLAG_CULL_BACK_FACING_TRIANGLES = 0x10;
static const uint RAY_FLAG_CULL_FRONT_FACING_TRIANGLES = 0x20;
static const uint RAY_FLAG_CULL_OPAQUE = 0x40;
static const uint RAY_FLAG_CULL_NON_OPAQUE = 0x80;
static const uint RAY_FLAG_SKIP_TRIANGLES = 0x100;
static const uint RAY_FLAG_SKIP_PROCEDURAL_PRIMITIVES = 0x200;
static const uint RAY_FLAG_FORCE_OPACITY_MICROMAP_2_STATE = 0x400;

static const uint HIT_KIND_TRIANGLE_FRONT_FACE = 0xFE;
static const uint HIT_KIND_TRIANGLE_BACK_FACE = 0xFF;

static const uint COMMITTED_NOTHING = 0;
static const uint COMMITTED_TRIANGLE_HIT = 1;
static const uint COMMITTED_PROCEDURAL_PRIMITIVE_HIT = 2;
static const uint CANDIDATE_NON_OPAQUE_TRIANGLE = 0;
static const uint CANDIDATE_PROCEDURAL_PRIMITIVE = 1;

struct RayDesc {
    float3 Origin;
    float TMin;
    float3 Direction;
    float TMax;
};

struct BuiltInTriangleIntersectionAttributes {
    float2 barycentrics;
};

[__facetRayTracing] void TraceRay<payload_t>(RaytracingAccelerationStructure AccelerationStructure, uint RayFlags,
    uint InstanceInclusionMask, uint RayContributionToHitGroupIndex,
    uint MultiplierForGeometryContributionToHitGroupIndex, uint MissShaderIndex, RayDesc Ray,
    inout payload_t Payload) {}
[__facetRayTracing] void CallShader<param_t>(uint ShaderIndex, inout param_t Parameter) {}
[__facetRayTracing] bool ReportHit<attr_t>(float THit, uint HitKind, attr_t Attributes) { return false; }
[__facetRayTracing] void IgnoreHit() {}
[__facetRayTracing] void AcceptHitAndEndSearch() {}

[__facetRayTracing] uint3 DispatchRaysIndex() { return uint3(0, 0, 0); }
[__facetRayTracing] uint3 DispatchRaysDimensions() { return uint3(0, 0, 0); }
[__facetRayTracing] float3 WorldRayOrigin() { return float3(0.0, 0.0, 0.0); }
[__facetRayTracing] float3 WorldRayDirection() { return float3(0.0, 0.0, 0.0); }
[__facetRayTracing] float3 ObjectRayOrigin() { return float3(0.0, 0.0, 0.0); }
[__facetRayTracing] float3 ObjectRayDirection() { return float3(0.0, 0.0, 0.0); }
[__facetRayTracing] float RayTMin() { return 0.0; }
[__facetRayTracing] float RayTCurrent() { return 0.0; }
[__facetRayTracing] uint RayFlags() { return 0; }
[__facetRayTracing] uint InstanceIndex() { return 0; }
[__facetRayTracing] uint InstanceID() { return 0; }
[__facetRayTracing] uint GeometryIndex() { return 0; }
[__facetRayTracing] uint PrimitiveIndex() { return 0; }
[__facetRayTracing] uint HitKind() { return 0; }
[__facetRayTracing] float3x4 ObjectToWorld() { return float3x4(0.0); }
[__facetRayTracing] float3x4 WorldToObject() { return float3x4(0.0); }
[__facetRayTracing] float3x4 ObjectToWorld3x4() { return float3x4(0.0); }
[__facetRayTracing] float3x4 WorldToObject3x4() { return float3x4(0.0); }
[__facetRayTracing] float4x3 ObjectToWorld4x3() { return float4x3(0.0); }
[__facetRayTracing] float4x3 WorldToObject4x3() { return float4x3(0.0); }

struct RayQuery<let rayFlagsGeneric : uint> {
    uint __facetHandle;

    [__facetRayTracing] [mutating] void TraceRayInline(RaytracingAccelerationStructure accelerationStructure,
        uint rayFlags, uint instanceInclusionMask, RayDesc ray) {}
    [__facetRayTracing] [mutating] bool Proceed() { return false; }
    [__facetRayTracing] [mutating] void Abort() {}
    [__facetRayTracing] [mutating] void CommitNonOpaqueTriangleHit() {}
    [__facetRayTracing] [mutating] void CommitProceduralPrimitiveHit(float tHit) {}
    [__facetRayTracing] uint CandidateType() { return 0; }
    [__facetRayTracing] uint CommittedStatus() { return 0; }
    [__facetRayTracing] bool CandidateProceduralPrimitiveNonOpaque() { return false; }
    [__facetRayTracing] float CandidateTriangleRayT() { return 0.0; }
    [__facetRayTracing] float CommittedRayT() { return 0.0; }
    [__facetRayTracing] uint CandidateInstanceIndex() { return 0; }
    [__facetRayTracing] uint CommittedInstanceIndex() { return 0; }
    [__facetRayTracing] uint CandidateInstanceID() { return 0; }
    [__facetRayTracing] uint CommittedInstanceID() { return 0; }
    [__facetRayTracing] uint CandidateInstanceContributionToHitGroupIndex() { return 0; }
    [__facetRayTracing] uint CommittedInstanceContributionToHitGroupIndex() { return 0; }
    [__facetRayTracing] uint CandidateGeometryIndex() { return 0; }
    [__facetRayTracing] uint CommittedGeometryIndex() { return 0; }
    [__facetRayTracing] uint CandidatePrimitiveIndex() { return 0; }
    [__facetRayTracing] uint CommittedPrimitiveIndex() { return 0; }
    [__facetRayTracing] float3 CandidateObjectRayOrigin() { return float3(0.0, 0.0, 0.0); }
    [__facetRayTracing] float3 CommittedObjectRayOrigin() { return float3(0.0, 0.0, 0.0); }
    [__facetRayTracing] float3 CandidateObjectRayDirection() { return float3(0.0, 0.0, 0.0); }
    [__facetRayTracing] float3 CommittedObjectRayDirection() { return float3(0.0, 0.0, 0.0); }
    [__facetRayTracing] float3x4 CandidateObjectToWorld3x4() { return float3x4(0.0); }
    [__facetRayTracing] float3x4 CommittedObjectToWorld3x4() { return float3x4(0.0); }
    [__facetRayTracing] float4x3 CandidateObjectToWorld4x3() { return float4x3(0.0); }
    [__facetRayTracing] float4x3 CommittedObjectToWorld4x3() { return float4x3(0.0); }
    [__facetRayTracing] float3x4 CandidateWorldToObject3x4() { return float3x4(0.0); }
    [__facetRayTracing] float3x4 CommittedWorldToObject3x4() { return float3x4(0.0); }
    [__facetRayTracing] float4x3 CandidateWorldToObject4x3() { return float4x3(0.0); }
    [__facetRayTracing] float4x3 CommittedWorldToObject4x3() { return float4x3(0.0); }
    [__facetRayTracing] float2 CandidateTriangleBarycentrics() { return float2(0.0, 0.0); }
    [__facetRayTracing] float2 CommittedTriangleBarycentrics() { return float2(0.0, 0.0); }
    [__facetRayTracing] bool CandidateTriangleFrontFace() { return false; }
    [__facetRayTracing] bool CommittedTriangleFrontFace() { return false; }
    [__facetRayTracing] float3 WorldRayOrigin() { return float3(0.0, 0.0, 0.0); }
    [__facetRayTracing] float3 WorldRayDirection() { return float3(0.0, 0.0, 0.0); }
    [__facetRayTracing] float RayTMin() { return 0.0; }
    [__facetRayTracing] uint RayFlags() { return 0; }
};
)slang";

// Names whose mention loads the module: its types and functions (the constants come with RayQuery and
// TraceRay, which take them, or are named by their common prefixes).
constexpr std::string_view kTriggers[] = {
    "RayDesc", "RayQuery", "RAY_FLAG_", "HIT_KIND_", "COMMITTED_", "CANDIDATE_", "TraceRay", "CallShader",
    "ReportHit", "IgnoreHit", "AcceptHitAndEndSearch", "DispatchRaysIndex", "DispatchRaysDimensions",
    "BuiltInTriangleIntersectionAttributes", "WorldRayOrigin", "WorldRayDirection", "ObjectRayOrigin",
    "ObjectRayDirection", "RayTCurrent", "RayTMin", "ObjectToWorld", "WorldToObject", "InstanceIndex", "InstanceID",
    "PrimitiveIndex", "GeometryIndex", "HitKind", "RayFlags",
};

bool identifierChar(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}

}  // namespace

std::string_view rayTracingModuleSource() { return kSource; }

bool mentionsRayTracing(std::string_view text) {
    // Every loaded source is scanned once, so this is on the front end's path: one vectorized search (find)
    // per distinct first letter of the triggers, comparing that letter's triggers where it starts a word.
    // A prefix trigger (RAY_FLAG_) may continue; a name must start a word.
    static const auto byFirst = [] {
        std::vector<std::pair<char, std::vector<std::string_view>>> table;
        for (std::string_view word : kTriggers) {
            auto it = std::find_if(table.begin(), table.end(), [&](const auto& e) { return e.first == word[0]; });
            if (it == table.end()) it = table.insert(table.end(), {word[0], {}});
            it->second.push_back(word);
        }
        return table;
    }();
    for (const auto& [first, words] : byFirst)
        for (size_t at = text.find(first); at != std::string_view::npos; at = text.find(first, at + 1)) {
            if (at > 0 && identifierChar(text[at - 1])) continue;
            for (std::string_view word : words)
                if (text.compare(at, word.size(), word) == 0) return true;
        }
    return false;
}

}  // namespace facet::compiler::sema
