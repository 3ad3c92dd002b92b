// An initializer list for a struct with constructors is a call of one: `{42}` calls __init(int), `{}` the one
// without arguments, `return {a, b};` too (Slang's rule; field defaults apply before the body runs).
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

struct TestClass {
    int a;
    int b = 2;
    __init() { a = 1; }
    __init(int x) { a = x * 10; }
    __init(int x, int y) { a = x; b = y; }
};

TestClass make(int v) { return { v, v + 1 }; }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    TestClass obj1 = {};
    TestClass obj2 = { 42 };
    TestClass obj3 = { 42, 43 };
    TestClass obj4 = make(5);
    outputBuffer[0] = obj1.a * 100 + obj1.b;
    outputBuffer[1] = obj2.a;
    outputBuffer[2] = obj2.b;
    outputBuffer[3] = obj3.a * 100 + obj3.b;
    outputBuffer[4] = obj4.a * 100 + obj4.b;
    TestClass obj5;
    outputBuffer[5] = obj5.a + obj5.b;
}
