// LightArray takes two generic arguments.
interface ILightEnv { float3 illuminate(float3 n); };
struct LightArray<L : ILightEnv, let N : int> { L lights[N]; };
struct PointLight : ILightEnv { float3 illuminate(float3 n) { return n; } };
LightArray<PointLight, 4, 2> gLights;
