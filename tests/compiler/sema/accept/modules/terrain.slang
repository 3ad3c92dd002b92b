// Uses the modules: `import heightfield;` (found in this folder) makes height() and normalAt() (from its
// included part) visible, and valueNoise() through heightfield's `__exported import noise`.
import heightfield;
import modules.noise;  // a dotted name: modules/noise.slang on the search path (the same module, checked once)

cbuffer Terrain {
    Heightfield gField;
    float3 gSunDir;
};

[shader("vertex")]
float4 terrainVertex(float2 xz : POSITION, out float3 normal : NORMAL) : SV_Position {
    float y = height(gField, xz);
    normal = normalAt(gField, xz, 0.01);
    float detail = valueNoise(xz * 64) * 0.01 + random(uint2(xz)) * 0;
    return float4(xz.x, y + detail, xz.y, 1);
}

[shader("fragment")]
float4 terrainFragment(float3 normal : NORMAL) : SV_Target {
    return float4(saturate(dot(normalize(normal), -gSunDir)) * float3(0.4, 0.6, 0.3), 1);
}
