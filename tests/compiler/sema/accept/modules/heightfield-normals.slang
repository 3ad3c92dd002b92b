implementing heightfield;

// A part of module `heightfield`: normals by central differences of the primary file's height().
float3 normalAt(Heightfield h, float2 p, float eps) {
    float dx = height(h, p + float2(eps, 0)) - height(h, p - float2(eps, 0));
    float dy = height(h, p + float2(0, eps)) - height(h, p - float2(0, eps));
    return normalize(float3(-dx, -dy, 2 * eps));
}
