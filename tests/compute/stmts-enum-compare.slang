// Comparisons of enum values: == and != between cases and variables, ordering by value.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

enum Priority { Idle = 0, Normal = 5, Urgent = 9 };

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Priority p = Normal;
    Priority q = Priority::Urgent;
    outputBuffer[0] = p == Normal ? 1 : 0;
    outputBuffer[1] = p != q ? 1 : 0;
    outputBuffer[2] = p < q ? 1 : 0;
    outputBuffer[3] = q <= Priority.Normal ? 1 : 0;
    outputBuffer[4] = Idle >= p ? 1 : 0;
    outputBuffer[5] = q > Idle ? 1 : 0;
    outputBuffer[6] = (p == q) ? 1 : 0;
    int count = 0;
    for (int i = 0; i < 10; ++i)
        if (Priority(i) >= Normal) count++;
    outputBuffer[7] = count;
}
