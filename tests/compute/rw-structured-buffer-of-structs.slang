// Writing whole structs and single fields of a RWStructuredBuffer: { float3 position; uint flags; }, 16 bytes.
//TEST_INPUT:ubuffer(data=[0 0 0 0  0 0 0 0  0 0 0 0], stride=16):out,name=outputBuffer
struct Particle {
    float3 position;
    uint flags;
};
RWStructuredBuffer<Particle> outputBuffer;

[numthreads(3, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    uint i = dispatchThreadID.x;
    Particle p;
    p.position = float3(i, i * 2, -1.0);
    p.flags = 0;
    outputBuffer[i] = p;
    outputBuffer[i].flags = 0xA0 + i;
    outputBuffer[i].position.z += 0.5;
}
