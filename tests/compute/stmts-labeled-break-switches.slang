// `break label;` from a switch nested in a switch leaves the outer switch; from a loop in a switch case; a
// label on a switch that is never broken to changes nothing.
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

int classify(int a, int b) {
    int r = 0;
    outer: switch (a) {
        case 0:
            switch (b) {
                case 0: r = 1; break outer;
                case 1: r = 2; break;  // leaves the inner switch only
                default: r = 3; break outer;
            }
            r += 10;  // after the inner switch, for b == 1
            break;
        case 1:
            for (int i = 0; i < 10; ++i) {
                r += i;
                if (r > 5) break outer;
            }
            r = -1;  // not reached: the loop always breaks outer
            break;
        default:
            r = 100;
    }
    return r;
}

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer[0] = classify(0, 0) * 100 + classify(0, 1);
    outputBuffer[1] = classify(0, 7);
    outputBuffer[2] = classify(1, 0);
    int n = 0;
    unused: switch (n) { case 0: n = 5; break; default: n = 6; }
    outputBuffer[3] = n + classify(2, 2);
}
