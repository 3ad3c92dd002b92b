// HLSL's byte-packed library functions: msad4 (masked sums of absolute byte differences at four alignments),
// dot4add_u8packed / dot4add_i8packed, D3DCOLORtoUBYTE4, HLSL 2021's elementwise and()/or(), and the
// deprecated noise(), which Slang defines as 0 outside D3D9's texture shaders.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<uint> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    uint4 sad = msad4(0x10002030u, uint2(0x14253647u, 0x0a0b0c0du), uint4(1, 2, 3, 4));
    outputBuffer[0] = sad.x;
    outputBuffer[1] = sad.y;
    outputBuffer[2] = sad.z;
    outputBuffer[3] = sad.w;
    outputBuffer[4] = dot4add_u8packed(0x01020304u, 0x05060708u, 10u);
    outputBuffer[5] = asuint(dot4add_i8packed(0xFF02FE04u, 0x0106FF08u, -3));
    int4 bytes = D3DCOLORtoUBYTE4(float4(0.25, 0.5, 1.0, 0.0));
    outputBuffer[6] = uint(bytes.x);
    outputBuffer[7] = uint(bytes.y);
    outputBuffer[8] = uint(bytes.z);
    outputBuffer[9] = uint(bytes.w);
    bool3 a = bool3(true, false, true);
    bool3 b = bool3(true, true, false);
    bool3 both = and(a, b);
    bool3 either = or(a, b);
    outputBuffer[10] = (both.x ? 1u : 0u) + (both.y ? 2u : 0u) + (both.z ? 4u : 0u);
    outputBuffer[11] = (either.x ? 1u : 0u) + (either.y ? 2u : 0u) + (either.z ? 4u : 0u);
    outputBuffer[12] = and(true, false) ? 1u : 0u;
    outputBuffer[13] = or(false, true) ? 1u : 0u;
    outputBuffer[14] = msad4(0u, uint2(0xffffffffu, 0xffffffffu), uint4(7, 7, 7, 7)).y;
    outputBuffer[15] = all(and(int2(1, 2), int2(3, 0)) == bool2(true, false)) ? 1u : 0u;
    outputBuffer[16] = uint(noise(float2(1.5, 2.5)) * 10.0 + noise(0.25) + 5.0);
}
