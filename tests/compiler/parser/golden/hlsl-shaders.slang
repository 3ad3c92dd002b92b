// Ordinary HLSL that must parse unchanged: vertex, pixel, compute, geometry and mesh entry points with
// semantics, attributes, interpolation modifiers, in / out / inout parameters, default arguments and
// prototypes.

struct VSInput
{
    float3 position : POSITION;
    float3 normal : NORMAL;
    float2 uv : TEXCOORD0;
};

struct VSOutput
{
    float4 position : SV_Position;
    nointerpolation uint id : ID;
    linear float2 uv : TEXCOORD0;
    centroid float3 normal : NORMAL;
    noperspective float depth : DEPTH;
};

float3 applyFog(float3 color, float distance, float density = 0.02);

VSOutput vsMain(VSInput input, uint vertexId : SV_VertexID)
{
    VSOutput output;
    output.position = mul(viewProj, float4(input.position, 1.0));
    output.id = vertexId;
    output.uv = input.uv;
    output.normal = normalize(input.normal);
    output.depth = output.position.z / output.position.w;
    return output;
}

float4 psMain(VSOutput input, bool front : SV_IsFrontFace) : SV_Target
{
    float4 albedo = gAlbedo.Sample(gLinear, input.uv);
    clip(albedo.a - 0.5);
    float ndotl = saturate(dot(input.normal, -lightDirection));
    precise float lit = ndotl * (front ? 1.0 : 0.5);
    return float4(applyFog(albedo.rgb * lit, input.depth), albedo.a);
}

[shader("compute")]
[numthreads(8, 8, 1)]
void csMain(uint3 id : SV_DispatchThreadID, uint3 local : SV_GroupThreadID, uint index : SV_GroupIndex)
{
    gCache[local.y][local.x] = gInput[id.xy];
    GroupMemoryBarrierWithGroupSync();
    float sum = 0;
    [unroll(3)]
    for (int dy = -1; dy <= 1; ++dy)
        [unroll] for (int dx = -1; dx <= 1; ++dx)
            sum += gCache[clamp(int(local.y) + dy, 0, 7)][clamp(int(local.x) + dx, 0, 7)];
    uint previous;
    InterlockedAdd(gCounters[0], 1, previous);
    gOutput[id.xy] = float4(sum / 9.0, 0, 0, 1);
}

[maxvertexcount(3)]
void gsMain(triangle VSOutput input[3], inout TriangleStream<VSOutput> stream)
{
    for (uint i = 0; i < 3; i++)
        stream.Append(input[i]);
    stream.RestartStrip();
}

[outputtopology("triangle")]
[numthreads(32, 1, 1)]
void msMain(uint tid : SV_GroupThreadID, out vertices VSOutput verts[64], out indices uint3 tris[126])
{
    SetMeshOutputCounts(3, 1);
}

void accumulate(in float value, out float result, inout float total, const uint weight = 1u)
{
    result = value * weight;
    total += result;
}
