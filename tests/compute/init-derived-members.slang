// Struct inheritance: a derived struct has its base's fields and methods, unqualified inside its own methods
// too, and converts to its base (arguments, initialization, assignment).
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

struct Base {
    int x;
    int twice() { return x * 2; }
};

struct Derived : Base {
    int y;
    int sum() { return x + y + twice(); }
};

struct Leaf : Derived {
    int z;
    int all() { return sum() * 100 + z; }
};

int readBase(Base b) { return b.x * 3; }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Derived d;
    d.x = 4;
    d.y = 5;
    outputBuffer[0] = d.x + d.y;
    outputBuffer[1] = d.twice();
    outputBuffer[2] = d.sum();
    outputBuffer[3] = readBase(d);
    Leaf l;
    l.x = 1; l.y = 2; l.z = 3;
    outputBuffer[4] = l.all();
    Base b = l;
    outputBuffer[5] = b.x + readBase(l);
    b = d;
    outputBuffer[6] = b.twice();
}
