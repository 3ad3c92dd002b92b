// sin, cos, tan, asin, acos, atan, atan2, rounded to thousandths.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

static const float kPi = 3.14159265;

int milli(float x) { return int(round(x * 1000)); }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer[0] = milli(sin(kPi / 6));
    outputBuffer[1] = milli(cos(kPi / 3));
    outputBuffer[2] = milli(tan(kPi / 4));
    outputBuffer[3] = milli(asin(1.0));
    outputBuffer[4] = milli(acos(0.0));
    outputBuffer[5] = milli(atan(1.0));
    outputBuffer[6] = milli(atan2(1.0, -1.0));
    outputBuffer[7] = milli(sin(-kPi / 2) + cos(kPi));
}
