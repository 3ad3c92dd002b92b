// A derived struct in buffers: its base part is its first member, laid out as a nested struct (std430: the
// float3 base rounds to 16 bytes, the derived field follows at 16), read and written through the base.
//TEST_INPUT:ubuffer(data=[1.0 2.0 3.0 0 4.0 0 0 0  5.0 6.0 7.0 0 8.0 0 0 0], stride=32):name=inputBuffer
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0  0 0 0 0 0 0 0 0], stride=32):out,name=outputBuffer
struct Base {
    float3 p;
    float sum() { return p.x + p.y + p.z; }
};
struct Derived : Base {
    float q;
};
StructuredBuffer<Derived> inputBuffer;
RWStructuredBuffer<Derived> outputBuffer;

[numthreads(2, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    uint i = dispatchThreadID.x;
    Derived d = inputBuffer[i];
    Derived o;
    o.p = d.p * 2.0;
    o.q = d.sum() + d.q;
    outputBuffer[i] = o;
}
