// A property named without `this.` inside its own type's methods, read and (in a [mutating] method) written.
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

struct Rect {
    int w;
    int h;
    property int area { get { return w * h; } }
    property int width { get { return w; } set { w = newValue; } }
    int doubledArea() { return area * 2 + this.area; }
    [mutating] void widen(int by) { width = width + by; this.width += 1; }
};

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Rect r;
    r.w = 3;
    r.h = 4;
    outputBuffer[0] = r.area;
    outputBuffer[1] = r.doubledArea();
    r.widen(2);
    outputBuffer[2] = r.w;
    outputBuffer[3] = r.area;
}
