// switch: cases, a shared body for two labels, fallthrough into the next case, default, and break.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

[numthreads(8, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    int i = int(dispatchThreadID.x);
    int r = 0;
    switch (i) {
    case 0:
        r = 100;
        break;
    case 1:
    case 2:
        r = 200 + i;
        break;
    case 3:
        r = 3;
    case 4:
        r += 40;
        break;
    case 6: {
        int t = i * i;
        r = t;
        break;
    }
    default:
        r = -1;
        break;
    }
    outputBuffer[i] = r;
}
