// A float3x3 in a cbuffer is stored row-major by default: three rows, each a float3 in its own 16 bytes.
//TEST_INPUT:cbuffer(data=[1.0 2.0 3.0 0  0.0 1.0 0.0 0  -1.0 0.0 2.0 0  4.0 5.0 6.0 0]):name=Transform
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0], stride=4):out,name=outputBuffer
cbuffer Transform {
    float3x3 gMatrix;
    float3 gVector;
};
RWStructuredBuffer<float> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    float3 a = mul(gMatrix, gVector);
    outputBuffer[0] = a.x;
    outputBuffer[1] = a.y;
    outputBuffer[2] = a.z;
    outputBuffer[3] = gMatrix[0][1];
    outputBuffer[4] = gMatrix[2][0];
    outputBuffer[5] = gMatrix[1].y;
}
