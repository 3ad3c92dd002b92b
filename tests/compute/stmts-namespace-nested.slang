// Nested namespaces: `namespace A { namespace B { } }`, `namespace A.B { }` and `namespace A::B { }` are the
// same namespace; a reopened namespace adds members; inner code sees the outer namespace's names.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

namespace Outer {
    int base() { return 100; }
    namespace Inner {
        int f() { return base() + 1; }
    }
}
namespace Outer.Inner {
    int g() { return f() + 10; }
}
namespace Outer::Inner {
    int h() { return g() + 1000; }
}
namespace Outer {
    int more() { return Inner::h() * 2; }
}

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer[0] = Outer::Inner::f();
    outputBuffer[1] = Outer.Inner.g();
    outputBuffer[2] = Outer::Inner.h();
    outputBuffer[3] = Outer.Inner::f() + Outer::base();
    outputBuffer[4] = Outer::more();
    outputBuffer[5] = Outer.more() - Outer::Inner::h();
}
