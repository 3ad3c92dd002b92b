// double vectors: elementwise arithmetic, dot, length, cross and swizzles on double2/double3.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    double3 a = double3(1.0l, 2.0l, 2.0l);
    double3 b = double3(0.5l, -1.0l, 4.0l);
    outputBuffer[0] = int(dot(a, b));
    outputBuffer[1] = int(length(a));
    double3 c = cross(a, b);
    outputBuffer[2] = int(c.x);
    outputBuffer[3] = int(c.y * 10);
    outputBuffer[4] = int(c.z * 10);
    double2 d = a.zy * 3.0l - b.xy;
    outputBuffer[5] = int(d.x * 10);
    outputBuffer[6] = int(d.y);
    outputBuffer[7] = int(float(distance(a, b) * distance(a, b)));
}
