// [mutating] methods change the value they are called on; a non-mutating method on a copy does not.
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

struct Counter {
    int value;
    int steps;
    [mutating] void add(int d) { value += d; steps++; }
    [mutating] void reset() { this.value = 0; }
    Counter incremented() {
        Counter c = this;
        c.add(1);
        return c;
    }
};

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Counter c = { 0, 0 };
    c.add(5);
    c.add(7);
    Counter d = c.incremented();
    outputBuffer[0] = c.value;
    outputBuffer[1] = c.steps;
    outputBuffer[2] = d.value;
    c.reset();
    outputBuffer[3] = c.value * 100 + c.steps;
}
