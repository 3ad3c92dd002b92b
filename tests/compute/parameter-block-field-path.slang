// `uniform(data=[...])` into a ParameterBlock by field path, through a nested struct and an array element.
//TEST_INPUT:uniform(data=[4]):name=gScene.light.count
//TEST_INPUT:uniform(data=[1.5 2.5]):name=gScene.weights[1]
//TEST_INPUT:uniform(data=[0.5]):name=gScene.weights[0].x
//TEST_INPUT:ubuffer(data=[0 0 0], stride=4):out,name=outputBuffer
struct Light {
    float intensity;
    int count;
};
struct Scene {
    Light light;
    float2 weights[2];
};
ParameterBlock<Scene> gScene;
RWStructuredBuffer<float> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer[0] = float(gScene.light.count) + gScene.light.intensity;
    outputBuffer[1] = gScene.weights[0].x + gScene.weights[0].y;
    outputBuffer[2] = gScene.weights[1].x * gScene.weights[1].y;
}
