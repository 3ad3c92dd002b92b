// inout parameters: the callee reads and updates the caller's variable, a vector component and an array element.
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

void swap(inout int a, inout int b) {
    int t = a;
    a = b;
    b = t;
}

void addTo(inout int target, int amount) { target += amount; }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    int x = 1, y = 2;
    swap(x, y);
    int arr[3] = { 10, 20, 30 };
    addTo(arr[1], 5);
    int2 v = int2(7, 8);
    addTo(v.y, 100);
    outputBuffer[0] = x;
    outputBuffer[1] = y;
    outputBuffer[2] = arr[1];
    outputBuffer[3] = v.y;
}
