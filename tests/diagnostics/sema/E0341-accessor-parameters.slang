// Accessors take what their kind needs: `get` nothing, `set` one value of the property's type.
struct Gauge {
    int raw;
    property int level {
        get(int scale) { return raw * scale; }
        set(float v) { raw = int(v); }
    }
    __subscript(int i) -> int {
        set(int a, int b) { raw = a + b; }
    }
};
