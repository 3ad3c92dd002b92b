// A subscript of a generic struct (element type and size parameters), with get/set and with ref.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

struct FixedArray<T, let N : int> {
    T items[N];
    __subscript(int i) -> T {
        get { return items[i % N]; }
        set { items[i % N] = newValue; }
    }
    int size() { return N; }
};

struct Slots<T> {
    T slot[2];
    __subscript(int i) -> T { ref { return slot[i]; } }
};

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    FixedArray<int, 3> a;
    for (int i = 0; i < a.size(); i++) a[i] = i + 1;
    a[4] += 10;   // item 1
    outputBuffer[0] = a[0] * 100 + a[1] * 10 + a[2];
    FixedArray<float, 2> f;
    f[0] = 1.5;
    f[1] = f[0] * 3.0;
    outputBuffer[1] = int(f[1] * 2.0);
    Slots<int2> s;
    s[0] = int2(1, 2);
    s[1] = int2(3, 4);
    s[1].y += s[0].x;
    outputBuffer[2] = s[1].y;
    outputBuffer[3] = s.slot[1].x + s[0].y;
    outputBuffer[4] = a.size() * 10 + f.size();
}
