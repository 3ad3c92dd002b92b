// `this` in extensions: fields read unqualified and through `this`, a [mutating] extension method that
// changes the value, and an extension method calling the struct's own methods.
//TEST_INPUT:ubuffer(data=[0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

struct Counter {
    int count;
    int get() { return count; }
};

extension Counter {
    [mutating] void add(int n) { this.count += n; }
    [mutating] void reset() { count = 0; }
    int getTwice() { return this.get() + get(); }
    Counter copyPlus(int n) {
        Counter c = this;
        c.add(n);
        return c;
    }
};

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Counter c;
    c.count = 1;
    c.add(4);
    outputBuffer[0] = c.get();
    outputBuffer[1] = c.getTwice();
    Counter d = c.copyPlus(10);
    c.reset();
    outputBuffer[2] = d.count * 100 + c.count;
}
