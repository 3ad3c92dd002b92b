// A type argument that does not conform to the parameter's bound.
interface ILightEnv { float3 illuminate(float3 n); };
struct Lambertian { float3 albedo; };
struct LightArray<L : ILightEnv, let N : int> { L lights[N]; };
LightArray<Lambertian, 4> gLights;
