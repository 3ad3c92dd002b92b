// Extensions: adding methods to a struct (used like its own), adding a conformance to a struct that did not
// declare it, and an interface extension that makes every conforming type meet a new requirement, so generic
// code bounded by the old interface may call it.
interface ILight {
    float3 radiance(float3 p);
};

interface IShadowCaster {
    float shadowBias();
};

struct SpotLight : ILight {
    float3 position;
    float3 direction;
    float3 color;
    float cosCutoff;
    float3 radiance(float3 p) {
        float3 l = normalize(p - position);
        return dot(l, direction) > cosCutoff ? color : float3(0, 0, 0);
    }
};

struct AreaLight : ILight {
    float3 center;
    float3 color;
    float size;
    float3 radiance(float3 p) { return color * size * size / max(dot(p - center, p - center), 1e-4); }
};

// New methods on an existing struct.
extension SpotLight {
    float coneAngle() { return acos(cosCutoff); }
    [mutating]
    void aim(float3 target) { direction = normalize(target - position); }
};

// Every light must now be a shadow caster; each light type supplies its bias in its own extension.
extension ILight : IShadowCaster {}

extension SpotLight : IShadowCaster {
    float shadowBias() { return 0.0005 / max(cosCutoff, 0.1); }
};

extension AreaLight : IShadowCaster {
    float shadowBias() { return 0.002 * size; }
};

// A conformance added to a struct that declared none.
struct Fog {
    float density;
};

interface IMedium {
    float transmittance(float distance);
};

extension Fog : IMedium {
    float transmittance(float distance) { return exp(-density * distance); }
};

float3 shadowed<L : ILight>(L light, float3 p, float depthDelta) {
    // shadowBias comes from the interface extension: it is a requirement of every ILight now.
    float lit = depthDelta > light.shadowBias() ? 0.0 : 1.0;
    return light.radiance(p) * lit;
}

float attenuate<M : IMedium>(M medium, float d) { return medium.transmittance(d); }

float3 use(SpotLight spot, AreaLight area, Fog fog, float3 p) {
    spot.aim(p);
    return (shadowed(spot, p, 0.001) + shadowed(area, p, 0.01)) * attenuate(fog, length(p)) + spot.coneAngle();
}
