// Overload resolution with struct inheritance: the exact type wins, then the nearest base.
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

struct A { int v; };
struct B : A { int w; };
struct C : B { int u; };

int which(A a) { return 1; }
int which(B b) { return 2; }
int onlyA(A a) { return a.v + 10; }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    A a; a.v = 1;
    B b; b.v = 2; b.w = 0;
    C c; c.v = 3; c.w = 0; c.u = 0;
    outputBuffer[0] = which(a);
    outputBuffer[1] = which(b);
    outputBuffer[2] = which(c);
    outputBuffer[3] = onlyA(c);
}
