// The modern form `property name : T`, with an explicit setter parameter `set(T v)` and `get()`.
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

struct Temperature {
    float kelvin;
    property celsius : float {
        get() { return kelvin - 273.0; }
        set(float c) { kelvin = c + 273.0; }
    }
    property fahrenheitTimes5 : int {
        get { return int(celsius * 9.0 + 160.0); }
    }
};

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Temperature t;
    t.kelvin = 300.0;
    outputBuffer[0] = int(t.celsius);
    t.celsius = 100.0;
    outputBuffer[1] = int(t.kelvin);
    outputBuffer[2] = t.fahrenheitTimes5;
    t.celsius = -40.0;
    outputBuffer[3] = t.fahrenheitTimes5;
}
