// `extension Box<int>` extends that one application of a generic struct; `extension<T> Box<T>` every one.
//TEST_INPUT:ubuffer(data=[0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

struct Box<T> { T v; };
extension Box<int> {
    int twice() { return v * 2; }
};
extension<T> Box<T> {
    T get() { return v; }
};

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Box<int> a;
    a.v = 4;
    Box<float> b;
    b.v = 1.5;
    outputBuffer[0] = a.twice();
    outputBuffer[1] = int(b.get() * 2.0);
    outputBuffer[2] = a.get() + a.twice();
}
