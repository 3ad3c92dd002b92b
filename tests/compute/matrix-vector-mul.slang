// mul(m, v) treats v as a column, mul(v, m) as a row; matrices built from rows in the shader.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<float> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    float3x3 m = float3x3(1, 2, 3,
                          4, 5, 6,
                          7, 8, 10);
    float3 v = float3(1, -1, 2);
    float3 mv = mul(m, v);
    float3 vm = mul(v, m);
    outputBuffer[0] = mv.x; outputBuffer[1] = mv.y; outputBuffer[2] = mv.z;
    outputBuffer[3] = vm.x; outputBuffer[4] = vm.y; outputBuffer[5] = vm.z;
}
