// The core module's IArithmetic: one generic add for int, uint, float and float3.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<float> outputBuffer;

T add<T : IArithmetic>(T a, T b) { return a + b; }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer[0] = add(3, 4);
    outputBuffer[1] = add(4000000u, 5u);
    outputBuffer[2] = add(1.5, 2.25);
    float3 v = add(float3(1, 2, 3), float3(10, 20, 30));
    outputBuffer[3] = v.x;
    outputBuffer[4] = v.y;
    outputBuffer[5] = v.z;
    outputBuffer[6] = add(-7, 2);
    outputBuffer[7] = add<float>(0.25, 0.5);
}
