// `reinterpret<T>(value)`: the bits of a value as another type no smaller than it, 32-bit words in field and
// component order (struct to vector, vector to struct, scalar to scalar, a larger target zero-filled).
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<uint> outputBuffer;

struct MyType
{
    int a;
    float2 b;
    uint c;
};

struct Mixed
{
    float x;
    int y[2];
};

struct Wide
{
    Mixed m;
    uint tail[3];
};

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    MyType value = { -5, float2(1.5, -2.0), 0xDEADBEEF };
    uint4 packed = reinterpret<uint4>(value);
    outputBuffer[0] = packed.x;
    outputBuffer[1] = packed.y;
    outputBuffer[2] = packed.z;
    outputBuffer[3] = packed.w;

    float4 asFloats = reinterpret<float4>(value);
    outputBuffer[4] = asuint(asFloats.y) ^ 1u;

    Mixed mixed = reinterpret<Mixed>(packed.yzw);
    outputBuffer[5] = asuint(mixed.x);
    outputBuffer[6] = uint(mixed.y[0]);
    outputBuffer[7] = uint(mixed.y[1] + 1);

    Wide wide = reinterpret<Wide>(mixed);
    outputBuffer[8] = wide.tail[0] + wide.tail[2] + 7u;
    outputBuffer[9] = uint(reinterpret<int>(value.c) >> 28);
    MyType back = reinterpret<MyType>(packed);
    outputBuffer[10] = uint(back.a + 100);
    outputBuffer[11] = uint(back.b.x * back.b.y * 4.0 + 100.0);
}
