// A ParameterBlock filled by `new{ ... }` with named fields that hold buffers (one of them `out`) and values.
struct Scene
{
    RWStructuredBuffer<int> result;
    StructuredBuffer<int> input;
    int factor;
};

//TEST_INPUT: set gScene = new{ result: out ubuffer(data=[0 0 0 0], stride=4), input: ubuffer(data=[1 2 3 4], stride=4), factor: 3 }
ParameterBlock<Scene> gScene;

[numthreads(4, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID)
{
    gScene.result[id.x] = gScene.input[id.x] * gScene.factor + int(id.x);
}
