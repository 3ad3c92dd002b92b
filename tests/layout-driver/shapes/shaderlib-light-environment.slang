// A light-environment block the renderer composes from a scene (samples/facet-render LightEnvironment): an
// ambient term, arrays of directional, point and spot lights, nested in LightPairs (shaderlib/lights).
import light_composites;
typedef LightPair<AmbientLight, LightPair<LightArray<DirectionalLight, 1>,
        LightPair<LightArray<PointLight, 4>, LightArray<SpotLight, 2> > > > SceneLights;
ParameterBlock<SceneLights> gShape;
RWStructuredBuffer<float> gOut;
[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) {
    float sum = gShape.head.color.x;
    sum += float(gShape.tail.head.count) + gShape.tail.head.lights[0].direction.y +
           gShape.tail.head.lights[0].intensity + gShape.tail.head.lights[0].color.z;
    PointLight p = gShape.tail.tail.head.lights[id.x & 3];
    sum += float(gShape.tail.tail.head.count) + p.position.x + p.range + p.color.y + p.intensity;
    SpotLight s = gShape.tail.tail.tail.lights[id.x & 1];
    sum += float(gShape.tail.tail.tail.count) + s.position.z + s.range + s.direction.x + s.intensity + s.color.x +
           s.innerConeCos + s.outerConeCos;
    gOut[id.x] = sum;
}
