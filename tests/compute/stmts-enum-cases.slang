// Enum case values: counting from 0, explicit values, counting on from an explicit value, values from
// constant expressions of earlier cases; cases reached unqualified, with `.` and with `::`.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

enum Level { Low, Mid, High = 10, Top, Alias = Mid, Combined = Top + High * 2 };
enum class Tag { First = -2, Second, Third };

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer[0] = int(Low);
    outputBuffer[1] = int(Level.Mid);
    outputBuffer[2] = int(Level::High);
    outputBuffer[3] = int(Top);
    outputBuffer[4] = int(Level.Alias);
    outputBuffer[5] = int(Level::Combined);
    outputBuffer[6] = int(Tag::First);
    outputBuffer[7] = int(Tag.Third);
}
