// Compiler options in the form Slang's harness passes them: -Xslang -matrix-layout-column-major (the data is
// in column-major order, as in Slang's column-major.slang), -compute-dispatch for several thread groups, and
// an -entry; the output is checked both against .expected and by FileCheck in Slang's text (hex words "%X").
//TEST(compute, vulkan):COMPARE_COMPUTE_EX(filecheck-buffer=BUF):-vk -compute -shaderobj -entry mainKernel -compute-dispatch 2,1,1 -Xslang -matrix-layout-column-major

struct Transform
{
    float4x4 m;
};

//TEST_INPUT:cbuffer(data=[1.0 0.0 0.0 10.0  0.0 1.0 0.0 20.0  0.0 0.0 1.0 30.0  0.0 0.0 0.0 1.0]):name matrixBuffer
ConstantBuffer<Transform> matrixBuffer;

//TEST_INPUT:ubuffer(data=[0 0 0 0  0 0 0 0], stride=4):out,name output
RWStructuredBuffer<uint> output;

[numthreads(4, 1, 1)]
void mainKernel(uint3 tid : SV_DispatchThreadID)
{
    float4 v = float4(1, 2, 3, 1);
    float4 r = mul(v, matrixBuffer.m);
    output[tid.x] = uint(r[tid.x % 4]) + tid.x * 100;
}

// BUF: B
// BUF-NEXT: {{7A|7B}}
// BUF-NEXT: E9
// BUF-NEXT: 12D
// BUF-NEXT: 19B
// BUF-DAG: 279
// BUF-DAG: 20A
// BUF-NOT: FFFFFFFF
// BUF: 2BD
