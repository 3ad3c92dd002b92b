// Operators declared inside the struct: instance members (`this` is the left operand) and static members.
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

struct Money {
    int cents;
    Money operator+(Money other) { Money m; m.cents = cents + other.cents; return m; }
    Money operator*(int times) { Money m; m.cents = this.cents * times; return m; }
    static Money operator-(Money a, Money b) { Money m; m.cents = a.cents - b.cents; return m; }
    Money doubled() { return this + this; }
};

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Money a;
    a.cents = 250;
    Money b;
    b.cents = 75;
    outputBuffer[0] = (a + b).cents;
    outputBuffer[1] = (a * 3 + b).cents;
    outputBuffer[2] = (a - b - b).cents;
    outputBuffer[3] = a.doubled().cents;
}
