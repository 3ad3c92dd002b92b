// Arrays: fixed-size locals, globals and fields, multi-dimensional, unsized parameters, arrays of structs,
// indexing with dynamic indices, passing to and returning from functions.
struct Cascade {
    float4x4 viewProj;
    float splitDepth;
};

cbuffer Shadows {
    Cascade gCascades[4];
    float4 gFrustumCorners[2][4];
};

float gGaussian[7];

int cascadeIndex(float viewDepth) {
    int index = 0;
    for (int i = 0; i < 3; ++i)
        if (viewDepth > gCascades[i].splitDepth) index = i + 1;
    return index;
}

float sum(float values[4]) {
    float s = 0;
    for (int i = 0; i < 4; ++i) s += values[i];
    return s;
}

float weighted(float values[7]) {
    float s = 0;
    [unroll]
    for (int i = 0; i < 7; ++i) s += values[i] * gGaussian[i];
    return s;
}

float3 corners(int plane) {
    float3 c = 0;
    for (int i = 0; i < 4; ++i) c += gFrustumCorners[plane][i].xyz;
    return c / 4;
}

float4 project(float3 worldPos, float viewDepth) {
    float local[4] = { 1, 2, 3, 4 };
    local[cascadeIndex(viewDepth)] = 0;
    float grid[2][3];
    grid[1][2] = sum(local);
    int counts[8];
    for (int i = 0; i < 8; ++i) counts[i] = i * i;
    return mul(gCascades[cascadeIndex(viewDepth)].viewProj, float4(worldPos, 1.0)) * grid[1][2] + counts[3];
}
