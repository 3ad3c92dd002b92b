// Prefix and postfix ++ and --: the value of the expression and the variable afterwards.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    int a = 5;
    int b = a++;
    int c = ++a;
    int d = a--;
    int e = --a;
    outputBuffer[0] = a;
    outputBuffer[1] = b;
    outputBuffer[2] = c;
    outputBuffer[3] = d;
    outputBuffer[4] = e;
    int arr[2] = { 1, 2 };
    arr[1]++;
    outputBuffer[5] = arr[1] * 10 + arr[0];
}
