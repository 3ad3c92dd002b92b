// Slang's ray-tracing declarations are known to the checker (RayDesc, RaytracingAccelerationStructure, RayQuery
// and its methods, TraceRay, ReportHit, IgnoreHit, AcceptHitAndEndSearch, DispatchRaysIndex/Dimensions, the
// RAY_FLAG_* constants, BuiltInTriangleIntersectionAttributes): a module written against them checks.
RaytracingAccelerationStructure scene;

struct Payload {
    float4 color;
    uint depth;
};

void raygen() {
    uint3 index = DispatchRaysIndex();
    uint3 size = DispatchRaysDimensions();
    RayDesc ray;
    ray.Origin = float3(float(index.x) / float(size.x), float(index.y) / float(size.y), 0.0);
    ray.TMin = 0.001;
    ray.Direction = float3(0.0, 0.0, 1.0);
    ray.TMax = 1000.0;
    Payload payload = { float4(0.0, 0.0, 0.0, 0.0), 0 };
    TraceRay(scene, RAY_FLAG_FORCE_OPAQUE | RAY_FLAG_CULL_BACK_FACING_TRIANGLES, 0xFF, 0, 1, 0, ray, payload);
}

void closestHit(inout Payload payload, BuiltInTriangleIntersectionAttributes attributes) {
    float3 barycentrics = float3(1.0 - attributes.barycentrics.x - attributes.barycentrics.y,
                                 attributes.barycentrics.x, attributes.barycentrics.y);
    payload.color = float4(barycentrics, RayTCurrent());
    payload.depth = HitKind() == HIT_KIND_TRIANGLE_FRONT_FACE ? 1 : 2;
}

void anyHit(inout Payload payload, BuiltInTriangleIntersectionAttributes attributes) {
    if (attributes.barycentrics.x > 0.5) IgnoreHit();
    else AcceptHitAndEndSearch();
}

struct SphereAttributes {
    float3 normal;
};

void intersection() {
    SphereAttributes a;
    a.normal = normalize(WorldRayOrigin() + WorldRayDirection() * RayTMin());
    bool accepted = ReportHit(1.0, 0, a);
}

float shadow(float3 origin, float3 direction) {
    RayQuery<RAY_FLAG_ACCEPT_FIRST_HIT_AND_END_SEARCH | RAY_FLAG_SKIP_PROCEDURAL_PRIMITIVES> query;
    RayDesc ray = { origin, 0.01, direction, 100.0 };
    query.TraceRayInline(scene, RAY_FLAG_NONE, 0xFF, ray);
    while (query.Proceed()) {
        if (query.CandidateType() == CANDIDATE_NON_OPAQUE_TRIANGLE) query.CommitNonOpaqueTriangleHit();
    }
    if (query.CommittedStatus() == COMMITTED_TRIANGLE_HIT) return query.CommittedRayT();
    return -1.0;
}

RWStructuredBuffer<float> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) {
    outputBuffer[id.x] = float(RAY_FLAG_CULL_OPAQUE);
}
