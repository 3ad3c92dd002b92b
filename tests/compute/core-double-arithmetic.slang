// double (and float64_t) arithmetic with precision a float lacks; 1.0l literals; conversions.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<uint> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    double big = 16777216.0l;
    double sum = big + 1.0l;
    outputBuffer[0] = uint(sum - big);
    float64_t third = 1.0l / 3.0l;
    outputBuffer[1] = uint(third * 3000000000.0l);
    double2 v = double2(0.1l, 0.2l) * 10.0l;
    outputBuffer[2] = uint(v.x + v.y);
    double r = sqrt(2.0l);
    outputBuffer[3] = uint(r * 1000000000.0l);
    outputBuffer[4] = uint(abs(-3.5l) * 2);
    outputBuffer[5] = uint(floor(7.9l) + ceil(0.1l));
    outputBuffer[6] = uint(min(2.0l, 5.0l) * max(3.0l, 1.0l));
    outputBuffer[7] = uint(double(4000000000u) / 2.0l);
}
