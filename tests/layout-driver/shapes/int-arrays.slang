// Arrays of int and uint2: every element rounded to 16 in std140.
struct S { int a[3]; uint2 b[2]; int c; };
ParameterBlock<S> gShape;
RWStructuredBuffer<float> gOut;
[numthreads(1, 1, 1)]
void computeMain(uint3 id : SV_DispatchThreadID) {
    float sum = float(gShape.c);
    for (int i = 0; i < 3; ++i) sum += float(gShape.a[i]);
    for (int j = 0; j < 2; ++j) sum += float(gShape.b[j].x + gShape.b[j].y);
    gOut[id.x] = sum;
}
