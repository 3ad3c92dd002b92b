// Arrays passed by value (the callee's writes stay local), as out and inout parameters, and returned in a struct.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

int sum(int values[4]) {
    int s = 0;
    for (int i = 0; i < 4; ++i) s += values[i];
    values[0] = 1000;
    return s;
}

void fill(out int values[4], int start) {
    for (int i = 0; i < 4; ++i) values[i] = start + i;
}

void doubleAll(inout int values[4]) {
    for (int i = 0; i < 4; ++i) values[i] *= 2;
}

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    int a[4];
    fill(a, 3);
    outputBuffer[0] = sum(a);
    outputBuffer[1] = a[0];
    doubleAll(a);
    outputBuffer[2] = a[3];
    outputBuffer[3] = sum(a);
    int b[4] = a;
    b[1] = -1;
    outputBuffer[4] = a[1] + b[1];
}
