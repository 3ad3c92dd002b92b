// StructuredBuffer of a struct with std430 layout: { int id; float2 uv; } is 16 bytes, uv at offset 8.
//TEST_INPUT:ubuffer(data=[1 0 0.5 0.25  2 0 1.5 2.0  3 0 -1.0 4.0  4 0 8.0 0.125], stride=16):name=inputBuffer
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
struct Sample {
    int id;
    float2 uv;
};
StructuredBuffer<Sample> inputBuffer;
RWStructuredBuffer<float> outputBuffer;

[numthreads(4, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Sample s = inputBuffer[dispatchThreadID.x];
    outputBuffer[dispatchThreadID.x] = float(s.id) * s.uv.x * s.uv.y;
}
