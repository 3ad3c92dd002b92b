// A value converts to an interface-typed value only when its type conforms to the interface.
interface IMaterial { float3 albedo(); };
struct Clay { float3 tint; };

float3 shade(Clay clay) {
    IMaterial m = clay;
    return clay.tint;
}
