// Methods read fields unqualified and through `this`, call other methods, and take parameters.
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

struct Rect {
    int w;
    int h;
    int area() { return w * h; }
    int perimeter() { return 2 * (this.w + this.h); }
    int scaledArea(int s) { return area() * s * s; }
    bool larger(Rect other) { return area() > other.area(); }
};

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Rect a = { 3, 4 };
    Rect b = { 5, 2 };
    outputBuffer[0] = a.area();
    outputBuffer[1] = b.perimeter();
    outputBuffer[2] = a.scaledArea(3);
    outputBuffer[3] = a.larger(b) ? 1 : 0;
}
