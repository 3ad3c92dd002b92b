// A value of interface type (an existential, which Slang boxes) is not supported: the note says to make the
// function generic in the material instead.
interface IMaterial { float3 albedo(); };
struct Clay : IMaterial { float3 albedo() { return float3(0.6, 0.5, 0.4); } };

float3 shade(Clay clay, float3 n, float3 l) {
    IMaterial m = clay;
    return max(dot(n, l), 0.0) * clay.albedo();
}
