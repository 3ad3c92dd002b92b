// A float4x4 row-major in a cbuffer, used with mul on both sides.
//TEST_INPUT:cbuffer(data=[1.0 0.0 0.0 10.0  0.0 2.0 0.0 20.0  0.0 0.0 3.0 30.0  0.0 0.0 0.0 1.0]):name=Camera
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
cbuffer Camera {
    float4x4 gWorld;
};
RWStructuredBuffer<float> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    float4 p = mul(gWorld, float4(1, 1, 1, 1));
    float4 q = mul(float4(1, 1, 1, 1), gWorld);
    outputBuffer[0] = p.x; outputBuffer[1] = p.y; outputBuffer[2] = p.z; outputBuffer[3] = p.w;
    outputBuffer[4] = q.x; outputBuffer[5] = q.y; outputBuffer[6] = q.z; outputBuffer[7] = q.w;
}
