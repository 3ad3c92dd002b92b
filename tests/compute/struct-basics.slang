// Struct values: field writes and reads, copies are independent, structs passed to and returned from functions.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

struct Point {
    int x;
    int y;
};

Point offset(Point p, int d) {
    Point q = p;
    q.x += d;
    q.y -= d;
    return q;
}

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Point a;
    a.x = 3;
    a.y = 4;
    Point b = a;
    b.x = 10;
    Point c = offset(a, 5);
    outputBuffer[0] = a.x;
    outputBuffer[1] = b.x;
    outputBuffer[2] = b.y;
    outputBuffer[3] = c.x;
    outputBuffer[4] = c.y;
}
