// A property requirement of an interface, met by a property in one struct and by a field in another, read
// and written through a generic function.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

interface IHasLevel {
    property int level { get; set; }
    property int maxLevel { get; }
}

struct Tank : IHasLevel {
    int litres;
    property int level {
        get { return litres / 10; }
        set { litres = newValue * 10; }
    }
    property int maxLevel { get { return 9; } }
};

struct Gauge : IHasLevel {
    int level;
    property maxLevel : int { get { return level + 100; } }
};

int raise<T : IHasLevel>(inout T t, int by) {
    t.level = t.level + by;
    t.level += 1;
    return t.maxLevel;
}

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    Tank tank;
    tank.litres = 35;
    Gauge gauge;
    gauge.level = 7;
    outputBuffer[0] = raise(tank, 2);
    outputBuffer[1] = tank.litres;
    outputBuffer[2] = raise(gauge, 5);
    outputBuffer[3] = gauge.level;
    outputBuffer[4] = tank.level;
    outputBuffer[5] = gauge.maxLevel;
}
