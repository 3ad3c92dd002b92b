// Comparison operator overloads returning bool, used in conditions, ?: and loops.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

struct Version {
    int major;
    int minor;
};
Version ver(int a, int b) { Version v; v.major = a; v.minor = b; return v; }
bool operator==(Version a, Version b) { return a.major == b.major && a.minor == b.minor; }
bool operator!=(Version a, Version b) { return !(a == b); }
bool operator<(Version a, Version b) { return a.major < b.major || (a.major == b.major && a.minor < b.minor); }
bool operator>=(Version a, Version b) { return !(a < b); }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Version a = ver(1, 4);
    Version b = ver(1, 10);
    Version c = ver(2, 0);
    outputBuffer[0] = (a < b ? 1 : 0) + (b < a ? 2 : 0) + (b < c ? 4 : 0);
    outputBuffer[1] = (a == ver(1, 4) ? 1 : 0) + (a != b ? 2 : 0) + (c != c ? 4 : 0);
    outputBuffer[2] = (c >= b ? 1 : 0) + (a >= b ? 2 : 0);
    int steps = 0;
    Version v = ver(0, 0);
    while (v < ver(1, 3)) {
        v.minor++;
        if (v.minor == 5) { v.major++; v.minor = 0; }
        steps++;
    }
    outputBuffer[3] = steps;
    if (v == ver(1, 3)) outputBuffer[4] = 77;
}
