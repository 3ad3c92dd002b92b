// A //TEST line as Slang's tests write it: -output-using-type prints each buffer as Slang's harness does (a
// "type:" line, then floats with %f, ints signed, uints unsigned), and filecheck-buffer=CHECK checks that text
// against the CHECK lines below. The harness-only options (-shaderobj, -compute, -vk) change nothing.
//TEST(compute):COMPARE_COMPUTE_EX(filecheck-buffer=CHECK):-slang -compute -shaderobj -output-using-type
//TEST(compute, vulkan):COMPARE_COMPUTE_EX(filecheck-buffer=CHECK):-vk -compute -shaderobj -output-using-type

//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=floats
RWStructuredBuffer<float> floats;
//TEST_INPUT:ubuffer(data=[0 0 0], stride=4):out,name=ints
RWStructuredBuffer<int> ints;
//TEST_INPUT:ubuffer(data=[0 0], stride=4):out,name=uints
RWStructuredBuffer<uint2> uints;

[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID)
{
    floats[0] = 1.5;
    floats[1] = -0.25;
    floats[2] = 1024.0;
    floats[3] = 0.0009765625;
    ints[0] = -7;
    ints[1] = 0;
    ints[2] = 2147483647;
    uints[0] = uint2(4294967295u, 42u);
}

// CHECK: type: float
// CHECK-NEXT: 1.500000
// CHECK-NEXT: -0.250000
// CHECK-NEXT: 1024.000000
// CHECK-NEXT: 0.000977
// CHECK-NEXT: type: int32_t
// CHECK-NEXT: -7
// CHECK-NEXT: 0
// CHECK-NEXT: 2147483647
// CHECK: type: uint32_t
// CHECK-NEXT: 4294967295
// CHECK-NEXT: 42
