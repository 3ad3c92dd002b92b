// unorm element modifiers (Slang's `RWTexture2D<unorm float4>`, `RWBuffer<unorm float4>`): the texels are
// 8-bit normalized integers (GLSL rgba8, the RHI's RGBA8Unorm), so a float written is clamped to [0, 1] and
// rounded to a multiple of 1/255, and reads give those multiples; data given as bytes reads as bytes / 255.
//TEST_INPUT: RWTexture2D(size=2, content=zero):name=img
//TEST_INPUT: RWTexture2D(size=4, content=one):name=ones
//TEST_INPUT:ubuffer(data=[0x40FF8000 0x00000000], stride=4):name=packed
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWTexture2D<unorm float4> img;
RWTexture2D<unorm float4> ones;
RWBuffer<unorm float4> packed;
RWStructuredBuffer<uint> outputBuffer;

uint4 bytes(float4 v) { return uint4(round(v * 255.0)); }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    img[uint2(1, 0)] = float4(0.25, 1.5, -0.25, 0.2);
    uint4 a = bytes(img[uint2(1, 0)]);
    outputBuffer[0] = a.x;
    outputBuffer[1] = a.y;
    outputBuffer[2] = a.z;
    outputBuffer[3] = a.w;
    uint4 o = bytes(ones[uint2(3, 2)]);
    outputBuffer[4] = o.x + o.y + o.z + o.w;
    uint4 p = bytes(packed[0]);
    outputBuffer[5] = p.x;
    outputBuffer[6] = p.y;
    outputBuffer[7] = p.z;
    outputBuffer[8] = p.w;
    packed[1] = float4(1.0, 0.0, 0.25, 2.0);
    uint4 q = bytes(packed.Load(1));
    outputBuffer[9] = q.x * 1000000 + q.y * 1000 + q.z;
    outputBuffer[10] = q.w;
    outputBuffer[11] = uint(img[uint2(0, 1)].x * 255.0);  // content=zero
}
