// Generic code stays generic in the IR: calls through a bound are witness calls, associated types stay
// symbolic, and every conformance (also one added by an extension) has a witness table.
interface IValue { float value(); };

interface IShape {
    associatedtype Measure : IValue;
    Measure measure();
    static float scale();
};

struct Length : IValue {
    float v;
    float value() { return v; }
};

struct Circle : IShape {
    float radius;
    typedef Length Measure;
    Length measure() { Length l; l.v = 6.2831853 * radius; return l; }
    static float scale() { return 2; }
};

struct Plain { float x; };
extension Plain : IValue { float value() { return x; } };

float total<S : IShape>(S shape) {
    S.Measure m = shape.measure();
    return m.value() * S.scale();
}

struct Many<S : IShape, let N : int> {
    S shapes[N];
    float sum() {
        float s = 0;
        for (int i = 0; i < N; i++) s += total(shapes[i]);
        return s;
    }
};
