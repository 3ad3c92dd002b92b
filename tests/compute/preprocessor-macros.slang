// The preprocessor: object-like and function-like macros, #if / #elif / #else, defined(), token pasting.
//TEST_INPUT:ubuffer(data=[0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

#define WIDTH 6
#define AREA(w, h) ((w) * (h))
#define PASTE(a, b) a##b
#if WIDTH > 8
#define MODE 1
#elif defined(WIDTH)
#define MODE 2
#else
#define MODE 3
#endif

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    int PASTE(my, Value) = 40;
    outputBuffer[0] = AREA(WIDTH, 1 + 1);
    outputBuffer[1] = MODE;
    outputBuffer[2] = myValue + 2;
#ifdef UNDEFINED_NAME
    outputBuffer[3] = -1;
#else
    outputBuffer[3] = __LINE__;
#endif
}
