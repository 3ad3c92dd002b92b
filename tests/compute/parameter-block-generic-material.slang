// ParameterBlock<Scene<M>> where M is bounded by an interface: the block's method calls go through M.
//TEST_INPUT: set gScene = new Scene<Scaled>{ new Scaled{ 4.0 }, out ubuffer(data=[0 0 0 0], stride=4) }
interface IMaterial {
    float shade(float x);
};
struct Scaled : IMaterial {
    float factor;
    float shade(float x) { return x * factor; }
};
struct Scene<M : IMaterial> {
    M material;
    RWStructuredBuffer<float> output;
};
ParameterBlock<Scene<Scaled> > gScene;

[numthreads(4, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    uint i = dispatchThreadID.x;
    gScene.output[i] = gScene.material.shade(float(i) + 0.5);
}
