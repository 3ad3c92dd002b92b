// Name lookup through namespaces: an inner namespace's name hides the outer one's inside it, the outer stays
// reachable qualified; enclosing namespaces' functions are visible unqualified.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

int value() { return 1; }
namespace A {
    int value() { return 10; }
    int fromA() { return value(); }
    namespace B {
        int value() { return 100; }
        int fromB() { return value() + A::value(); }
        int outer() { return fromA(); }  // an enclosing namespace's function, unqualified
    }
}

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer[0] = value();
    outputBuffer[1] = A::fromA();
    outputBuffer[2] = A::B::fromB();
    outputBuffer[3] = A.B.value() + A.value();
    outputBuffer[4] = A::B::outer();
}
