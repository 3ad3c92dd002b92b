// What the three designs (blocks, uber, preprocessor) share outside materials and lights: the camera and
// per-draw transform data, the vertex format and its transformation, and the output encoding. It declares
// no parameters, so every design keeps its own parameter layout.
module frame;

__exported import bxdf;

// The view of a frame. viewProj maps world space to clip space (column vectors: clip = mul(viewProj, p)).
struct Camera {
    float4x4 viewProj;
    float3 position;
    float exposure;
};

// One draw's object-to-world transform; normalMatrix is the inverse transpose of world.
struct DrawTransform {
    float4x4 world;
    float4x4 normalMatrix;
};

// One interleaved vertex (stride 48; offsets 0, 12, 24, 32; locations 0..3). tangent.w is the handedness.
struct VertexInput {
    float3 position : POSITION;
    float3 normal : NORMAL;
    float2 uv : TEXCOORD0;
    float4 tangent : TANGENT;
};

// The vertex stage's output: clip position and the world-space surface the fragment stage shades.
struct VertexOutput {
    float4 position : SV_Position;
    SurfaceGeometry geom;
};

// Transforms one vertex to world and clip space. (Matrices, not the Camera and DrawTransform structs, because
// the blocks design holds those in parameter blocks, which convert to their contents only through members.)
VertexOutput transformVertex(VertexInput input, float4x4 viewProj, float4x4 world, float4x4 normalMatrix) {
    float4 worldPosition = mul(world, float4(input.position, 1.0));
    VertexOutput o;
    o.position = mul(viewProj, worldPosition);
    o.geom.position = worldPosition.xyz;
    o.geom.normal = safeNormalize(mul(normalMatrix, float4(input.normal, 0.0)).xyz);
    o.geom.uv = input.uv;
    // A mirroring world matrix reverses cross(normal, tangent): flip the handedness with it (the bitangent
    // is cross(n, t) * w in world space), so mirrored normal maps bump the same way.
    float mirrored = dot(cross(world[0].xyz, world[1].xyz), world[2].xyz) < 0.0 ? -1.0 : 1.0;
    o.geom.tangent = float4(safeNormalize(mul(world, float4(input.tangent.xyz, 0.0)).xyz), input.tangent.w * mirrored);
    return o;
}

// The interpolated surface, renormalized (interpolation shortens normals).
SurfaceGeometry fragmentGeometry(SurfaceGeometry geom) {
    SurfaceGeometry g = geom;
    g.normal = safeNormalize(geom.normal);
    return g;
}

// The direction from the shading point towards the camera.
float3 viewDirection(SurfaceGeometry geom, float3 cameraPosition) {
    return safeNormalize(cameraPosition - geom.position);
}

// Linear radiance to display values: exponential tone map 1 - exp(-c * exposure), then gamma 1 / 2.2.
float3 encodeOutput(float3 color, float exposure) {
    float3 mapped = float3(1.0, 1.0, 1.0) - exp(-max(color, float3(0.0, 0.0, 0.0)) * exposure);
    return pow(saturate(mapped), float3(1.0 / 2.2, 1.0 / 2.2, 1.0 / 2.2));
}
