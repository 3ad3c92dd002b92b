// Slang's `func name(x : T) -> R` declarations: free, with default and inout parameters, without a result
// (void), generic, static and instance members, and as interface requirements met by either syntax.
//TEST_INPUT:ubuffer(data=[0 0 0 0 0 0 0], stride=4):out,name=outputBuffer
RWStructuredBuffer<int> outputBuffer;

interface IShape {
    func area() -> int;
    int sides();
}

struct Square : IShape {
    var side : int;
    func area() -> int { return side * side; }
    func sides() -> int { return 4; }
    static func unit() -> Square { Square s; s.side = 1; return s; }
    [mutating] func grow(by : int = 1) { side += by; }
};

func add(x : int, y : int = 10) -> int { return x + y; }
func accumulate(total : inout int, value : int) { total += value; }
func twiceOut(x : int, result : out int) { result = x * 2; }
func shapeScore<T : IShape>(shape : T) -> int { return shape.area() * 10 + shape.sides(); }

[numthreads(1, 1, 1)]
void computeMain(uint3 dispatchThreadID : SV_DispatchThreadID) {
    outputBuffer[0] = add(3, 4);
    outputBuffer[1] = add(5);
    int total = 1;
    accumulate(total, 6);
    accumulate(total, 7);
    outputBuffer[2] = total;
    int t;
    twiceOut(21, t);
    outputBuffer[3] = t;
    Square s = Square.unit();
    s.grow(2);
    s.grow();
    outputBuffer[4] = s.area();
    outputBuffer[5] = shapeScore(s);
    outputBuffer[6] = shapeScore(Square.unit());
}
