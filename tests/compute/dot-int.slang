// dot on integer vectors (HLSL allows it; GLSL's dot takes floats only).
//TEST_INPUT:ubuffer(data=[0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    int3 a = int3(1, -2, 3);
    int3 b = int3(4, 5, -6);
    outputBuffer[0] = dot(a, b);
    uint2 u = uint2(7, 8);
    outputBuffer[1] = int(dot(u, u));
}
