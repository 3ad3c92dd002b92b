// getCount() of an unsized array: its length is known only at run time.
RWStructuredBuffer<int> outputBuffer;

int count(int values[]) {
    return values.getCount();
}

[numthreads(1, 1, 1)]
void computeMain() {
    int a[2] = { 1, 2 };
    outputBuffer[0] = count(a);
}
