// DisneyBRDF claims IBxDF; the extension of IBxDF adds a requirement it does not meet.
struct QuadLight { float3 intensity; };
interface IBxDF { float3 eval(float3 wo, float3 wi); };
interface IAcceptQuadLight { float3 acceptQuadLight(QuadLight light, float3 wo); };
extension IBxDF : IAcceptQuadLight {}
struct DisneyBRDF : IBxDF {
    float3 baseColor;
    float3 eval(float3 wo, float3 wi) { return baseColor; }
};
